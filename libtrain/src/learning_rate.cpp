#include "rose/train/learning_rate.h"

#include <algorithm>
#include <cmath>

namespace rose::train {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInitialDivisor = 25.0;  // OneCycleLR's div_factor
constexpr double kFinalDivisor = 1e4;     // and final_div_factor

double cosine_between(double start, double end, double fraction) {
  return end + (start - end) / 2.0 * (std::cos(kPi * fraction) + 1.0);
}

}  // namespace

double one_cycle_learning_rate(double peak_lr, double warmup_fraction, int step, int total_steps) {
  const double initial = peak_lr / kInitialDivisor;
  const double final_lr = initial / kFinalDivisor;
  const double peak_step = warmup_fraction * total_steps - 1.0;
  const double last_step = total_steps - 1.0;
  if (step <= peak_step)
    return cosine_between(initial, peak_lr, peak_step <= 0 ? 1.0 : step / peak_step);
  const double span = last_step - peak_step;
  return cosine_between(peak_lr, final_lr,
                        span <= 0 ? 1.0 : std::min(1.0, (step - peak_step) / span));
}

}  // namespace rose::train
