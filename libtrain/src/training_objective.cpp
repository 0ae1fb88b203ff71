#include "rose/train/training_objective.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void freeze_batch_norm_except(torch::nn::Module& network, const std::vector<std::string>& trained) {
  if (std::find(trained.begin(), trained.end(), "all") != trained.end()) return;
  for (const auto& child : network.named_children())
    if (std::find(trained.begin(), trained.end(), child.key()) == trained.end())
      freeze_batch_norm(*child.value());
}

void check_module_names(torch::nn::Module& network, const std::vector<std::string>& names,
                        const std::string& key) {
  std::vector<std::string> modules;
  std::string known;
  for (const auto& child : network.named_children()) {
    modules.push_back(child.key());
    known += child.key() + ", ";
  }
  // AFEM and the foundation model are optional parts of RoSe (enhancement: false, the ablation's
  // feature extractors): a recipe naming them holds for the networks that lack them, where they
  // have nothing to normalise.
  const auto optional_module = [](const std::string& name) {
    return name == "enhance_block" || name == "backbone";
  };
  for (const std::string& name : names)
    if (name != "all" && !optional_module(name) &&
        std::find(modules.begin(), modules.end(), name) == modules.end())
      throw std::invalid_argument(key + ": the network has no module '" + name + "' (" + known +
                                  "or all)");
}

std::vector<torch::Tensor> disparities_of(const model::RaftStereoOutput& output) {
  std::vector<torch::Tensor> disparities;
  for (const torch::Tensor& flow : output.flows) disparities.push_back(-flow);
  return disparities;
}

DisparityLabeller rose_labeller(model::RoseNetwork network, int iterations, bool enhance) {
  return [network, iterations, enhance](const torch::Tensor& left,
                                        const torch::Tensor& right) mutable {
    torch::NoGradGuard no_grad;
    return network
        ->forward(normalized(left), normalized(right), iterations, /*test_mode=*/true, enhance)
        .disparity();
  };
}

DisparityLabeller raft_stereo_labeller(model::RaftStereo network, int iterations) {
  return [network, iterations](const torch::Tensor& left, const torch::Tensor& right) mutable {
    torch::NoGradGuard no_grad;
    return network->forward(left * 255.0, right * 255.0, iterations, /*test_mode=*/true)
        .disparity();
  };
}

TrainingObjective::TrainingObjective(const TrainingRecipe& recipe, model::RoseNetwork student,
                                     DisparityLabeller teacher, bool afem_trained)
    : recipe_(recipe),
      student_(std::move(student)),
      teacher_(std::move(teacher)),
      afem_trained_(afem_trained) {
  TORCH_CHECK(recipe.step != TrainingStep::kDistill || teacher_,
              "the distill step needs a teacher");
  student_->set_tempered_upsampling(recipe.loss.upsampling_temperature);
}

double TrainingObjective::sequence_gamma() const {
  const int n = recipe_.schedule.train_iterations;
  if (!recipe_.loss.adjust_gamma || n < 2) return recipe_.loss.gamma;
  return std::pow(recipe_.loss.gamma, 15.0 / (n - 1));
}

BatchLoss TrainingObjective::operator()(const TrainingBatch& batch, int step) {
  switch (recipe_.step) {
    case TrainingStep::kPretrain:
      return supervised(batch);
    case TrainingStep::kPhotometric:
      return photometric_only(batch);
    case TrainingStep::kSelf:
      return step < recipe_.schedule.afem_warmup_steps ? afem_warmup(batch)
                                                       : scene_correspondence(batch);
    case TrainingStep::kDistill:
      return distillation(batch);
  }
  TORCH_CHECK(false, "unknown training step");
}

std::pair<torch::Tensor, torch::Tensor> TrainingObjective::self_supervision(
    const ViewDisparities& disparities, const torch::Tensor& left_image,
    const torch::Tensor& right_image) const {
  const LossRecipe& options = recipe_.loss;
  const torch::Tensor left = options.imagenet_loss_images ? normalized(left_image) : left_image;
  const torch::Tensor right = options.imagenet_loss_images ? normalized(right_image) : right_image;
  const double gamma = sequence_gamma();
  torch::Tensor photo = torch::zeros({}, left.options());
  torch::Tensor smooth = torch::zeros({}, left.options());
  // The right view's terms are the left view's of the mirrored, swapped pair.
  const auto add_view = [&](const std::vector<torch::Tensor>& maps, const torch::Tensor& target,
                            const torch::Tensor& source) {
    const std::size_t count = maps.size();
    const std::size_t first = options.self_supervise_every_iteration ? 0 : count - 1;
    for (std::size_t i = first; i < count; ++i) {
      const double weight = std::pow(gamma, static_cast<double>(count - 1 - i));
      photo = photo + weight * photometric_loss(target, source, maps[i], options.photometric);
      const double scale = options.smoothness_scale > 0
                               ? options.smoothness_scale
                               : 1.0 / static_cast<double>(maps[i].size(3));
      smooth = smooth +
               weight * smoothness_loss(maps[i], target, scale, options.smoothness_by_weight_sum);
    }
  };
  add_view(disparities.left, left, right);
  if (!disparities.mirrored_right.empty())
    add_view(disparities.mirrored_right, flip_horizontally(right), flip_horizontally(left));
  return {options.photometric_weight * photo, options.smoothness_weight * smooth};
}

TrainingObjective::ViewDisparities TrainingObjective::predict_views(const torch::Tensor& left,
                                                                    const torch::Tensor& right,
                                                                    bool enhance,
                                                                    model::RoseOutput* output) {
  const int iterations = recipe_.schedule.train_iterations;
  *output = student_->forward(normalized(left), normalized(right), iterations, false, enhance);
  ViewDisparities views;
  views.left = disparities_of(*output);
  if (recipe_.loss.bidirectional) {
    // The right view's disparity, mirrored: the mirrored right image is a left image.
    const model::RoseOutput mirrored =
        student_->forward(normalized(flip_horizontally(right)), normalized(flip_horizontally(left)),
                          iterations, false, enhance);
    views.mirrored_right = disparities_of(mirrored);
  }
  return views;
}

torch::Tensor TrainingObjective::consistency_mask(const DisparityLabeller& labeller,
                                                  const torch::Tensor& left_disparity,
                                                  const torch::Tensor& left,
                                                  const torch::Tensor& right,
                                                  const torch::Tensor& mirrored_right) const {
  torch::NoGradGuard no_grad;
  // The right view's disparity from the mirrored, swapped pair: mirrored, the right image is a
  // left image whose match lies to its left.
  const torch::Tensor mirrored_disparity =
      mirrored_right.defined() ? mirrored_right
                               : labeller(flip_horizontally(right), flip_horizontally(left));
  const torch::Tensor right_disparity = flip_horizontally(mirrored_disparity.detach());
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
  model::RoseOutput output;
  const ViewDisparities views =
      predict_views(batch.adverse_left, batch.adverse_right, afem_trained_, &output);
  // The network sees the augmented views; the loss compares the views as rendered, which agree
  // at the true disparity (per-view jitter does not).
  const auto [photo, smooth] =
      self_supervision(views, batch.plain_adverse_left, batch.plain_adverse_right);
  BatchLoss loss;
  loss.total = photo + smooth;
  loss.terms = {{"photometric", photo.item<double>()}, {"smoothness", smooth.item<double>()}};
  return loss;
}

BatchLoss TrainingObjective::scene_correspondence(const TrainingBatch& batch) {
  const LossRecipe& weights = recipe_.loss;
  const bool enhance_clear = student_->config().enhances_clear_views();
  // Clear branch: the original feature extractor (AFEM too in the released variant).
  model::RoseOutput clear;
  const ViewDisparities clear_views =
      predict_views(batch.clear_left, batch.clear_right, enhance_clear, &clear);
  const torch::Tensor clear_disparity = clear_views.left.back().detach();
  torch::Tensor mask = consistency_mask(
      rose_labeller(student_, recipe_.schedule.train_iterations, enhance_clear), clear_disparity,
      batch.clear_left, batch.clear_right,
      clear_views.mirrored_right.empty() ? torch::Tensor() : clear_views.mirrored_right.back());
  if (weights.consistency_ground_truth_mask) {
    TORCH_CHECK(batch.disparity.defined(), "consistency_ground_truth_mask needs ground truth");
    mask =
        mask * batch.disparity_valid * (batch.disparity < weights.max_disparity).to(torch::kFloat);
  }
  // The paper warps the clear pair as rendered; the released code warps the augmented adverse one.
  const bool on_adverse = weights.photometric_on_adverse;
  const auto [photo, smooth] =
      self_supervision(clear_views, on_adverse ? batch.adverse_left : batch.plain_clear_left,
                       on_adverse ? batch.adverse_right : batch.plain_clear_right);

  // Adverse branch (AFEM on): its features and disparities against the clear branch's.
  const torch::Tensor clear_left_features = clear.left_features.detach();
  const torch::Tensor clear_right_features = clear.right_features.detach();
  const auto consistency_terms = [this, batch, clear_left_features, clear_right_features,
                                  clear_disparity, mask](BatchLoss& loss) {
    const LossRecipe& w = recipe_.loss;
    const model::RoseOutput adverse =
        student_->forward(normalized(batch.adverse_left), normalized(batch.adverse_right),
                          recipe_.schedule.train_iterations, false, /*enhance=*/true);
    const torch::Tensor features =
        w.feature_weight * 0.5 *
        (feature_consistency_loss(adverse.left_features, clear_left_features, w.feature_distance) +
         feature_consistency_loss(adverse.right_features, clear_right_features,
                                  w.feature_distance));
    const torch::Tensor consistency =
        w.disparity_weight * sequence_loss(disparities_of(adverse), clear_disparity, mask,
                                           sequence_gamma(), w.consistency_penalty,
                                           w.consistency_mean);
    loss.total =
        loss.total.defined() ? loss.total + features + consistency : features + consistency;
    loss.terms["feature_consistency"] = features.item<double>();
    loss.terms["disparity_consistency"] = consistency.item<double>();
  };

  BatchLoss loss;
  loss.total = photo + smooth;
  loss.terms = {{"photometric", photo.item<double>()}, {"smoothness", smooth.item<double>()}};
  loss.valid_fraction = smallest_share(mask);
  loss.skipped = loss.valid_fraction < weights.min_valid_fraction;
  if (weights.separate_consistency_update) {
    // The released step 1: this update on L_photo + L_s, then a forward of the updated network
    // on the adverse pair against the clear branch's targets from before it.
    loss.next = [consistency_terms, skipped = loss.skipped] {
      BatchLoss second;
      consistency_terms(second);
      second.skipped = skipped;
      return second;
    };
  } else {
    consistency_terms(loss);
  }
  return loss;
}

BatchLoss TrainingObjective::afem_warmup(const TrainingBatch& batch) {
  std::pair<torch::Tensor, torch::Tensor> clear, adverse;
  {
    // Both targets and AFEM's inputs as the branches of step 1 compute them; only AFEM trains.
    torch::NoGradGuard no_grad;
    clear =
        student_->matching_features(normalized(batch.clear_left), normalized(batch.clear_right));
    if (student_->config().enhances_clear_views())
      clear = {student_->enhance(clear.first), student_->enhance(clear.second)};
    adverse = student_->matching_features(normalized(batch.adverse_left),
                                          normalized(batch.adverse_right));
  }
  const FeatureDistance distance = recipe_.loss.feature_distance;
  const torch::Tensor features =
      0.5 * (feature_consistency_loss(student_->enhance(adverse.first), clear.first, distance) +
             feature_consistency_loss(student_->enhance(adverse.second), clear.second, distance));
  BatchLoss loss;
  loss.total = features;
  loss.terms["afem_warmup_feature_consistency"] = features.item<double>();
  return loss;
}

BatchLoss TrainingObjective::distillation(const TrainingBatch& batch) {
  const int iterations = recipe_.schedule.train_iterations;
  // The teacher labels the clear pair as rendered, whatever the student's augmentation.
  torch::Tensor target = teacher_(batch.plain_clear_left, batch.plain_clear_right);
  const torch::Tensor checked =
      consistency_mask(teacher_, target, batch.plain_clear_left, batch.plain_clear_right);
  // M_v (the paper), or the teacher's range with the check deciding only whether the batch is
  // skipped (the released step 2).
  torch::Tensor mask =
      recipe_.loss.distillation_range_mask
          ? ((target > 0) & (target < recipe_.loss.max_disparity)).to(torch::kFloat)
          : checked;
  torch::Tensor left = batch.adverse_left, right = batch.adverse_right;
  if (recipe_.loss.student_sees_both) {
    left = torch::cat({batch.clear_left, left});
    right = torch::cat({batch.clear_right, right});
    target = torch::cat({target, target});
    mask = torch::cat({mask, mask});
  }
  const model::RoseOutput student =
      student_->forward(normalized(left), normalized(right), iterations, false, /*enhance=*/true);
  BatchLoss loss;
  loss.total = recipe_.loss.disparity_weight *
               sequence_loss(disparities_of(student), target, mask, sequence_gamma(),
                             recipe_.loss.consistency_penalty, recipe_.loss.consistency_mean);
  loss.terms["distillation"] = loss.total.item<double>();
  loss.valid_fraction = smallest_share(checked);
  loss.skipped = loss.valid_fraction < recipe_.loss.min_valid_fraction;
  return loss;
}

}  // namespace rose::train
