#include "rose/train/training_objective.h"

#include <cmath>

#include "rose/train/losses.h"

namespace rose::train {

namespace {

torch::Tensor normalized(const torch::Tensor& unit_rgb) {
  return model::imagenet_normalized(unit_rgb * 255.0);
}

// The smallest share of pixels `mask` keeps in any example of the batch.
double smallest_share(const torch::Tensor& mask) {
  return mask.flatten(1).mean(1).min().item<double>();
}

}  // namespace

void freeze_batch_norm(torch::nn::Module& module) {
  for (const auto& child : module.modules(/*include_self=*/false))
    if (dynamic_cast<torch::nn::BatchNorm2dImpl*>(child.get())) child->eval();
}

std::vector<torch::Tensor> disparities_of(const model::RaftStereoOutput& output) {
  std::vector<torch::Tensor> disparities;
  for (const torch::Tensor& flow : output.flows) disparities.push_back(-flow);
  return disparities;
}

TrainingObjective::TrainingObjective(const TrainingRecipe& recipe, model::RoseNetwork student,
                                     model::RoseNetwork teacher)
    : recipe_(recipe), student_(std::move(student)), teacher_(std::move(teacher)) {
  TORCH_CHECK(recipe.step != TrainingStep::kDistill || teacher_, "the distill step needs a teacher");
}

double TrainingObjective::sequence_gamma() const {
  const int n = recipe_.schedule.train_iterations;
  if (!recipe_.loss.adjust_gamma || n < 2) return recipe_.loss.gamma;
  return std::pow(recipe_.loss.gamma, 15.0 / (n - 1));
}

BatchLoss TrainingObjective::operator()(const TrainingBatch& batch) {
  switch (recipe_.step) {
    case TrainingStep::kPretrain: return supervised(batch);
    case TrainingStep::kPhotometric: return photometric_only(batch);
    case TrainingStep::kSelf: return scene_correspondence(batch);
    case TrainingStep::kDistill: return distillation(batch);
  }
  TORCH_CHECK(false, "unknown training step");
}

std::pair<torch::Tensor, torch::Tensor> TrainingObjective::self_supervision(
    const std::vector<torch::Tensor>& disparities, const torch::Tensor& left,
    const torch::Tensor& right) const {
  const double gamma = sequence_gamma();
  const std::size_t count = disparities.size();
  torch::Tensor photo = torch::zeros({}, left.options());
  torch::Tensor smooth = torch::zeros({}, left.options());
  for (std::size_t i = 0; i < count; ++i) {
    const double weight = std::pow(gamma, static_cast<double>(count - 1 - i));
    photo = photo + weight * photometric_loss(left, right, disparities[i], recipe_.loss.photometric);
    smooth = smooth + weight * smoothness_loss(disparities[i], left, recipe_.loss.smoothness_scale);
  }
  return {recipe_.loss.photometric_weight * photo, recipe_.loss.smoothness_weight * smooth};
}

torch::Tensor TrainingObjective::consistency_mask(model::RoseNetwork& network,
                                                  const torch::Tensor& left_disparity,
                                                  const torch::Tensor& left,
                                                  const torch::Tensor& right, bool enhance) const {
  torch::NoGradGuard no_grad;
  // The right view's disparity from the mirrored, swapped pair: mirrored, the right image is a
  // left image whose match lies to its left.
  const model::RoseOutput mirrored =
      network->forward(normalized(flip_horizontally(right)), normalized(flip_horizontally(left)),
                       recipe_.schedule.train_iterations, /*test_mode=*/true, enhance);
  const torch::Tensor right_disparity = flip_horizontally(mirrored.disparity());
  return left_right_consistency(left_disparity.detach(), right_disparity, recipe_.loss.tau);
}

BatchLoss TrainingObjective::supervised(const TrainingBatch& batch) {
  TORCH_CHECK(batch.disparity.defined(), "the supervised step needs ground truth");
  const bool enhance = student_->config().enhances_clear_views();
  const model::RoseOutput output =
      student_->forward(normalized(batch.clear_left), normalized(batch.clear_right),
                        recipe_.schedule.train_iterations, false, enhance);
  const torch::Tensor valid =
      batch.disparity_valid * (batch.disparity < recipe_.loss.max_disparity).to(torch::kFloat);
  BatchLoss loss;
  loss.total = sequence_loss(disparities_of(output), batch.disparity, valid, sequence_gamma());
  loss.terms["sequence_l1"] = loss.total.item<double>();
  loss.valid_fraction = smallest_share(valid);
  loss.skipped = loss.valid_fraction < recipe_.loss.min_valid_fraction;
  return loss;
}

BatchLoss TrainingObjective::photometric_only(const TrainingBatch& batch) {
  const model::RoseOutput output =
      student_->forward(normalized(batch.adverse_left), normalized(batch.adverse_right),
                        recipe_.schedule.train_iterations, false, /*enhance=*/true);
  const auto [photo, smooth] =
      self_supervision(disparities_of(output), batch.adverse_left, batch.adverse_right);
  BatchLoss loss;
  loss.total = photo + smooth;
  loss.terms = {{"photometric", photo.item<double>()}, {"smoothness", smooth.item<double>()}};
  return loss;
}

BatchLoss TrainingObjective::scene_correspondence(const TrainingBatch& batch) {
  const LossRecipe& weights = recipe_.loss;
  const int iterations = recipe_.schedule.train_iterations;
  const bool enhance_clear = student_->config().enhances_clear_views();
  // Clear branch: the original feature extractor (AFEM too in the released variant).
  const model::RoseOutput clear =
      student_->forward(normalized(batch.clear_left), normalized(batch.clear_right), iterations,
                        false, enhance_clear);
  // Adverse branch: AFEM on.
  const model::RoseOutput adverse =
      student_->forward(normalized(batch.adverse_left), normalized(batch.adverse_right),
                        iterations, false, /*enhance=*/true);
  const std::vector<torch::Tensor> clear_disparities = disparities_of(clear);
  const torch::Tensor clear_disparity = clear_disparities.back().detach();
  const torch::Tensor mask = consistency_mask(student_, clear_disparity, batch.clear_left,
                                              batch.clear_right, enhance_clear);

  const bool on_adverse = weights.photometric_on_adverse;
  const auto [photo, smooth] =
      self_supervision(clear_disparities, on_adverse ? batch.adverse_left : batch.clear_left,
                       on_adverse ? batch.adverse_right : batch.clear_right);
  const torch::Tensor features =
      weights.feature_weight * 0.5 *
      (feature_consistency_loss(adverse.left_features, clear.left_features.detach(),
                                weights.feature_distance) +
       feature_consistency_loss(adverse.right_features, clear.right_features.detach(),
                                weights.feature_distance));
  const torch::Tensor consistency =
      weights.disparity_weight * sequence_loss(disparities_of(adverse), clear_disparity, mask,
                                               sequence_gamma(), weights.consistency_penalty);
  BatchLoss loss;
  loss.total = photo + smooth + features + consistency;
  loss.terms = {{"photometric", photo.item<double>()},
                {"smoothness", smooth.item<double>()},
                {"feature_consistency", features.item<double>()},
                {"disparity_consistency", consistency.item<double>()}};
  loss.valid_fraction = smallest_share(mask);
  loss.skipped = loss.valid_fraction < weights.min_valid_fraction;
  return loss;
}

BatchLoss TrainingObjective::distillation(const TrainingBatch& batch) {
  const int iterations = recipe_.schedule.train_iterations;
  const bool enhance_clear = teacher_->config().enhances_clear_views();
  torch::Tensor target, mask;
  {
    torch::NoGradGuard no_grad;
    target = teacher_
                 ->forward(normalized(batch.clear_left), normalized(batch.clear_right), iterations,
                           /*test_mode=*/true, enhance_clear)
                 .disparity();
    mask = consistency_mask(teacher_, target, batch.clear_left, batch.clear_right, enhance_clear);
  }
  torch::Tensor left = batch.adverse_left, right = batch.adverse_right;
  if (recipe_.loss.student_sees_both) {
    left = torch::cat({batch.clear_left, left});
    right = torch::cat({batch.clear_right, right});
    target = torch::cat({target, target});
    mask = torch::cat({mask, mask});
  }
  const model::RoseOutput student = student_->forward(normalized(left), normalized(right),
                                                      iterations, false, /*enhance=*/true);
  BatchLoss loss;
  loss.total = recipe_.loss.disparity_weight *
               sequence_loss(disparities_of(student), target, mask, sequence_gamma(),
                             recipe_.loss.consistency_penalty);
  loss.terms["distillation"] = loss.total.item<double>();
  loss.valid_fraction = smallest_share(mask);
  loss.skipped = loss.valid_fraction < recipe_.loss.min_valid_fraction;
  return loss;
}

}  // namespace rose::train
