#pragma once

// The learning rate of each step: "a cosine schedule with a warm-up" (paper §IV-C), as PyTorch's
// OneCycleLR with cosine annealing computes it (the schedule of the released code and of
// RAFT-Stereo): from lr/25 up to lr over the warm-up fraction of the steps, then down to
// lr/25/1e4 at the last step, both halves along a cosine.

namespace rose::train {

// `step` 0-based, of `total_steps`.
double one_cycle_learning_rate(double peak_lr, double warmup_fraction, int step, int total_steps);

}  // namespace rose::train
