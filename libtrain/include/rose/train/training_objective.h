#pragma once

// The loss of one batch for each training step (recipe.step): which images go through which
// branch, which terms are computed and how they are weighted (paper §III-B, §III-C; the released
// code's choices where LossRecipe selects them).

#include <torch/torch.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rose/model/raft_stereo.h"
#include "rose/model/rose_network.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_set.h"

namespace rose::train {

struct BatchLoss {
  torch::Tensor total;                  // what is back-propagated
  std::map<std::string, double> terms;  // each weighted term's value, for the log
  double valid_fraction = 1.0;          // smallest per-example share of pixels the mask keeps
  bool skipped = false;                 // below recipe.loss.min_valid_fraction: no update
  // A second update of the same batch, computed after this one is applied (the released step 1's
  // consistency update); empty for one update per batch.
  std::function<BatchLoss()> next;
};

// A frozen network's test-mode disparity [B, 1, H, W] (positive, in pixels) of a pair of RGB
// images in [0, 1] ([B, 3, H, W]): the teacher of the distill step.
using DisparityLabeller =
    std::function<torch::Tensor(const torch::Tensor& left, const torch::Tensor& right)>;

// A RoSe teacher: `iterations` GRU iterations, AFEM on the pair when `enhance`.
DisparityLabeller rose_labeller(model::RoseNetwork network, int iterations, bool enhance);
// A RAFT-Stereo teacher (official weights): its own input convention (0..255).
DisparityLabeller raft_stereo_labeller(model::RaftStereo network, int iterations);

class TrainingObjective {
 public:
  // `teacher` only for the distill step. `afem_trained`: whether the student's AFEM holds trained
  // or loaded weights; the photometric baseline runs it only then.
  TrainingObjective(const TrainingRecipe& recipe, model::RoseNetwork student,
                    DisparityLabeller teacher = {}, bool afem_trained = true);

  // The loss of update `step` (0-based) on `batch`.
  BatchLoss operator()(const TrainingBatch& batch, int step);

  // The sequence weight base for N iterations (gamma, or RAFT-Stereo's adjusted gamma).
  double sequence_gamma() const;

 private:
  BatchLoss supervised(const TrainingBatch& batch);
  BatchLoss photometric_only(const TrainingBatch& batch);
  BatchLoss scene_correspondence(const TrainingBatch& batch);
  BatchLoss distillation(const TrainingBatch& batch);
  BatchLoss afem_warmup(const TrainingBatch& batch);

  // Every iteration's disparity of the left view and, with loss.bidirectional, of the right view
  // mirrored (the left view's of the mirrored, swapped pair).
  struct ViewDisparities {
    std::vector<torch::Tensor> left, mirrored_right;
  };
  // The student's training forward on a pair (and its mirror image with loss.bidirectional).
  ViewDisparities predict_views(const torch::Tensor& left, const torch::Tensor& right, bool enhance,
                                model::RoseOutput* output);
  // Photometric and smoothness terms of every prediction, weighted as a sequence, on the images
  // `left` and `right` ([0, 1]; ImageNet-normalised first with loss.imagenet_loss_images).
  std::pair<torch::Tensor, torch::Tensor> self_supervision(const ViewDisparities& disparities,
                                                           const torch::Tensor& left,
                                                           const torch::Tensor& right) const;
  // The left-right consistency mask of the prediction `left_disparity` for the pair; the
  // mirrored right disparity is `labeller`'s unless given.
  torch::Tensor consistency_mask(const DisparityLabeller& labeller,
                                 const torch::Tensor& left_disparity, const torch::Tensor& left,
                                 const torch::Tensor& right,
                                 const torch::Tensor& mirrored_right = torch::Tensor()) const;

  TrainingRecipe recipe_;
  model::RoseNetwork student_;
  DisparityLabeller teacher_;
  bool afem_trained_ = true;
};

// Puts every BatchNorm layer of `module` in eval mode (running statistics frozen), as
// RAFT-Stereo's training does after module.train().
void freeze_batch_norm(torch::nn::Module& module);
// Freezes the BatchNorm layers of every top-level module of `network` not named in `trained`
// ("all": none); the named ones normalise with batch statistics and update their running ones.
void freeze_batch_norm_except(torch::nn::Module& network, const std::vector<std::string>& trained);
// Throws std::invalid_argument (naming `key`) for a name that is not a top-level module of
// `network` nor "all" nor one of RoSe's optional modules (enhance_block, backbone).
void check_module_names(torch::nn::Module& network, const std::vector<std::string>& names,
                        const std::string& key);

// Positive disparities of every iteration of a forward.
std::vector<torch::Tensor> disparities_of(const model::RaftStereoOutput& output);

}  // namespace rose::train
