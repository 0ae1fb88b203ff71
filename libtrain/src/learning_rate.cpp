#include "rose/train/learning_rate.h"

#include <algorithm>
#include <cmath>

namespace rose::train {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInitialDivisor = 25.0;  // OneCycleLR's div_factor
constexpr double kFinalDivisor = 1e4;     // and final_div_factor

double between(Anneal anneal, double start, double end, double fraction) {
  if (anneal == Anneal::kLinear) return start + (end - start) * fraction;
  return end + (start - end) / 2.0 * (std::cos(kPi * fraction) + 1.0);
}

}  // namespace

Anneal anneal_from_name(const std::string& name) {
  if (name == "cosine") return Anneal::kCosine;
  if (name == "linear") return Anneal::kLinear;
  throw std::invalid_argument("must be cosine or linear, not '" + name + "'");
}

std::string anneal_name(Anneal anneal) { return anneal == Anneal::kLinear ? "linear" : "cosine"; }

double one_cycle_learning_rate(const OneCycle& cycle, int step) {
  const double initial = cycle.peak_lr / kInitialDivisor;
  const double final_lr = initial / kFinalDivisor;
  const double peak_step = cycle.warmup_fraction * cycle.total_steps - 1.0;
  const double last_step = cycle.total_steps - 1.0;
  if (step <= peak_step)
    return between(cycle.anneal, initial, cycle.peak_lr, peak_step <= 0 ? 1.0 : step / peak_step);
  const double span = last_step - peak_step;
  return between(cycle.anneal, cycle.peak_lr, final_lr,
                 span <= 0 ? 1.0 : std::min(1.0, (step - peak_step) / span));
}

double one_cycle_learning_rate(double peak_lr, double warmup_fraction, int step, int total_steps) {
  return one_cycle_learning_rate(OneCycle{peak_lr, warmup_fraction, total_steps, Anneal::kCosine},
                                 step);
}

}  // namespace rose::train
