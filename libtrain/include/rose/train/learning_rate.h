#pragma once

// The learning rate of each step: "a cosine schedule with a warm-up" (paper §IV-C), as PyTorch's
// OneCycleLR computes it (the schedule of the released code and of RAFT-Stereo): from lr/25 up to
// lr over the warm-up fraction of the schedule's steps, then down to lr/25/1e4 at its last step,
// both halves along a cosine, or along straight lines (anneal_strategy='linear', the released
// pre-training's).

#include <stdexcept>
#include <string>

namespace rose::train {

enum class Anneal { kCosine, kLinear };
Anneal anneal_from_name(const std::string& name);  // "cosine", "linear"; std::invalid_argument
std::string anneal_name(Anneal anneal);

struct OneCycle {
  double peak_lr = 2e-4;
  double warmup_fraction = 0.05;
  // The schedule's length, which may run past the training's last step (the released scripts
  // give OneCycleLR num_steps + 100 / + 10, so they stop before the rate reaches its floor).
  int total_steps = 1;
  Anneal anneal = Anneal::kCosine;
};

// `step` 0-based.
double one_cycle_learning_rate(const OneCycle& cycle, int step);
// The cosine schedule of `total_steps`.
double one_cycle_learning_rate(double peak_lr, double warmup_fraction, int step, int total_steps);

}  // namespace rose::train
