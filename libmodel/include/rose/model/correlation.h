#pragma once

// RAFT-Stereo's 1-D correlation: left features against the right features of the same row,
// divided by sqrt(channels), in a pyramid averaged along x; each lookup samples 2r + 1 values per
// level around the current match (linear interpolation, zero outside the row).
//
// AllPairsCorrelation builds the whole volume once (memory H x W x W per image, the official
// "reg"); OnTheFlyCorrelation correlates at lookup time against a pyramid of pooled right
// features (memory of the features only, the official "alt"). Both give the same values: the
// correlation is linear in the right features, so pooling either commutes.

#include <torch/torch.h>

#include <memory>
#include <vector>

#include "rose/model/raft_stereo_config.h"

namespace rose::model {

class Correlation {
 public:
  virtual ~Correlation() = default;
  // coords: [B, 2, H, W] match positions in the right view (x, y) -> [B, levels (2r+1), H, W].
  virtual torch::Tensor lookup(const torch::Tensor& coords) const = 0;
};

class AllPairsCorrelation : public Correlation {
 public:
  AllPairsCorrelation(const torch::Tensor& left, const torch::Tensor& right, int levels,
                      int radius);
  torch::Tensor lookup(const torch::Tensor& coords) const override;

 private:
  int levels_, radius_;
  std::vector<torch::Tensor> pyramid_;  // [B*H*W1, 1, 1, W2 / 2^i]
};

class OnTheFlyCorrelation : public Correlation {
 public:
  OnTheFlyCorrelation(const torch::Tensor& left, const torch::Tensor& right, int levels,
                      int radius);
  torch::Tensor lookup(const torch::Tensor& coords) const override;

 private:
  int levels_, radius_;
  torch::Tensor left_;
  std::vector<torch::Tensor> right_pyramid_;  // [B, C, H, W2 / 2^i]
};

std::unique_ptr<Correlation> make_correlation(CorrelationKind kind, const torch::Tensor& left,
                                              const torch::Tensor& right, int levels, int radius);

}  // namespace rose::model
