#pragma once

// How the gradients of data-parallel processes become one: each process's gradients, averaged
// over all of them, so that N processes with batch B take the step one process with batch N x B
// would. One process needs none (LocalAverager).

#include <torch/torch.h>

#include <vector>

namespace rose::train {

class GradientAverager {
 public:
  virtual ~GradientAverager() = default;
  virtual int rank() const = 0;
  virtual int world_size() const = 0;
  // Replaces each gradient by the mean over the processes (in place).
  virtual void average(std::vector<torch::Tensor>& gradients) = 0;
  // Whether every process is still there; throws with a clear message otherwise.
  virtual void barrier() = 0;
};

class LocalAverager : public GradientAverager {
 public:
  int rank() const override { return 0; }
  int world_size() const override { return 1; }
  void average(std::vector<torch::Tensor>&) override {}
  void barrier() override {}
};

}  // namespace rose::train
