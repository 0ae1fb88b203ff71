#pragma once

// The loss of one batch for each training step (recipe.step): which images go through which
// branch, which terms are computed and how they are weighted (paper §III-B, §III-C; the released
// code's choices where LossRecipe selects them).

#include <torch/torch.h>

#include <map>
#include <string>

#include "rose/model/rose_network.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_set.h"

namespace rose::train {

struct BatchLoss {
  torch::Tensor total;                   // what is back-propagated
  std::map<std::string, double> terms;   // each weighted term's value, for the log
  double valid_fraction = 1.0;           // smallest per-example share of pixels the mask keeps
  bool skipped = false;                  // below recipe.loss.min_valid_fraction: no update
};

class TrainingObjective {
 public:
  // `teacher` only for the distill step: frozen, in eval mode.
  TrainingObjective(const TrainingRecipe& recipe, model::RoseNetwork student,
                    model::RoseNetwork teacher = nullptr);

  BatchLoss operator()(const TrainingBatch& batch);

  // The sequence weight base for N iterations (gamma, or RAFT-Stereo's adjusted gamma).
  double sequence_gamma() const;

 private:
  BatchLoss supervised(const TrainingBatch& batch);
  BatchLoss photometric_only(const TrainingBatch& batch);
  BatchLoss scene_correspondence(const TrainingBatch& batch);
  BatchLoss distillation(const TrainingBatch& batch);

  // Photometric and smoothness terms of every prediction, weighted as a sequence.
  std::pair<torch::Tensor, torch::Tensor> self_supervision(const std::vector<torch::Tensor>& disparities,
                                                           const torch::Tensor& left,
                                                           const torch::Tensor& right) const;
  // The left-right consistency mask of `network`'s prediction `left_disparity` for the pair.
  torch::Tensor consistency_mask(model::RoseNetwork& network, const torch::Tensor& left_disparity,
                                 const torch::Tensor& left, const torch::Tensor& right,
                                 bool enhance) const;

  TrainingRecipe recipe_;
  model::RoseNetwork student_;
  model::RoseNetwork teacher_;
};

// Puts every BatchNorm layer of `module` in eval mode (running statistics frozen), as
// RAFT-Stereo's training does after module.train().
void freeze_batch_norm(torch::nn::Module& module);

// Positive disparities of every iteration of a forward.
std::vector<torch::Tensor> disparities_of(const model::RaftStereoOutput& output);

}  // namespace rose::train
