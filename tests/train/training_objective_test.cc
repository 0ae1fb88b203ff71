// The loss of each training step as TrainingObjective composes it, against values computed by
// hand: a network whose flow head is zero predicts disparity 0 at every iteration whatever its
// input, so each step's total follows from the recipe's weights and the images it is given. What
// this pins down is the composition: which images each term compares (the plain ones, not the
// jittered network inputs), the sequence weights, the loss weights and the masks.

#include "rose/train/training_objective.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "rose/data/dataset_manifest.h"
#include "rose/model/rose_config.h"

namespace rose::train {
namespace {

constexpr int kIterations = 3;
constexpr int kHeight = 64, kWidth = 128;

TrainingRecipe recipe(const std::string& name, std::vector<std::string> settings = {}) {
  for (const char* common :
       {"catalog=unused.db", "train_iterations=3", "loss.gamma=0.9", "loss.adjust_gamma=false",
        "loss.alpha=0.85", "loss.ssim_window=box3", "loss.photometric_penalty=l1",
        "loss.every_iteration=true", "loss.imagenet_loss_images=false", "loss.bidirectional=false"})
    settings.push_back(common);
  return load_training_recipe(data::default_manifest_folder() / "train" / (name + ".yaml"),
                              settings);
}

// The recipe's network with its flow head zeroed: every iteration predicts 0.
model::RoseNetwork still_network(const TrainingRecipe& r) {
  torch::manual_seed(3);
  model::RoseNetwork network(r.network.value_or(model::RoseConfig{}));
  torch::NoGradGuard no_grad;
  for (auto& item : network->named_parameters())
    if (item.key().find("flow_head") != std::string::npos) item.value().zero_();
  return network;
}

torch::Tensor constant_image(double value) { return torch::full({1, 3, kHeight, kWidth}, value); }
torch::Tensor noise_image(int seed) {
  torch::manual_seed(seed);
  return torch::rand({1, 3, kHeight, kWidth});
}

// A batch of noise: clear views as rendered, and an adverse pair of their own.
TrainingBatch noise_batch() {
  TrainingBatch batch;
  batch.clear_left = batch.plain_clear_left = noise_image(5);
  batch.clear_right = batch.plain_clear_right = noise_image(6);
  batch.adverse_left = noise_image(7);
  batch.adverse_right = noise_image(8);
  batch.weathers = {"rain"};
  return batch;
}

// Σ γ^k over the iterations: the weight of a term that is the same at every iteration.
double sequence_weight_sum() {
  double sum = 0;
  for (int k = 0; k < kIterations; ++k) sum += std::pow(0.9, k);
  return sum;
}

// The paper's photometric term of two constant images at disparity 0 (every pixel in view): the
// 3x3 SSIM of constants a and b is (2ab + C1) / (a² + b² + C1), the intensity term |a - b|.
double photometric_of_constants(double a, double b) {
  const double c1 = 0.01 * 0.01;
  const double ssim = (2 * a * b + c1) / (a * a + b * b + c1);
  return 0.85 * (1 - ssim) / 2 + 0.15 * std::abs(a - b);
}

TEST(TrainingObjective, SupervisedIsTheSequenceL1ToTheGroundTruth) {
  const TrainingRecipe r = recipe("sample-pretrain");
  TrainingObjective objective(r, still_network(r));
  TrainingBatch batch;
  batch.clear_left = noise_image(1);
  batch.clear_right = noise_image(2);
  batch.disparity = torch::full({1, 1, kHeight, kWidth}, 4.0);
  batch.disparity_valid = torch::ones({1, 1, kHeight, kWidth});
  batch.disparity_valid.index_put_({0, 0, 0}, 0.0);  // a row without ground truth
  batch.disparity.index_put_({0, 0, 0}, 1000.0);     // whose value must not count
  batch.weathers = {"clear"};
  const BatchLoss loss = objective(batch, 0);
  EXPECT_NEAR(loss.total.item<double>(), 4.0 * sequence_weight_sum(), 1e-5);
  EXPECT_NEAR(loss.terms.at("sequence_l1"), 4.0 * sequence_weight_sum(), 1e-5);
  EXPECT_NEAR(loss.valid_fraction, 63.0 / 64.0, 1e-9);
}

TEST(TrainingObjective, PhotometricComparesThePlainViewsNotTheJitteredInputs) {
  const TrainingRecipe r = recipe("sample-photometric");
  TrainingObjective objective(r, still_network(r), {}, /*afem_trained=*/false);
  TrainingBatch batch;
  // The network sees jittered noise; the loss must compare the views as rendered.
  batch.adverse_left = noise_image(3);
  batch.adverse_right = noise_image(4);
  batch.plain_adverse_left = constant_image(0.6);
  batch.plain_adverse_right = constant_image(0.4);
  batch.weathers = {"fog"};
  const BatchLoss loss = objective(batch, 0);
  const double photo =
      r.loss.photometric_weight * sequence_weight_sum() * photometric_of_constants(0.6, 0.4);
  // float32 SSIM computes a variance as E[x²] - μ², which leaves about 1e-8 beside C2 = 9e-4.
  EXPECT_NEAR(loss.terms.at("photometric"), photo, 1e-3 * photo);
  EXPECT_NEAR(loss.terms.at("smoothness"), 0.0, 1e-9);  // a constant map is smooth
  EXPECT_NEAR(loss.total.item<double>(), photo, 1e-3 * photo);
  // Views that agree at the predicted disparity score nothing.
  batch.plain_adverse_right = constant_image(0.6);
  EXPECT_NEAR(objective(batch, 0).total.item<double>(), 0.0, 1e-5);
}

TEST(TrainingObjective, DistillationIsTheTeachersLabelsWhereTheyAreConsistentAndInView) {
  const TrainingRecipe r = recipe("sample-distill", {"teacher=unused.ckpt"});
  // A teacher that says 3 px everywhere: consistent with itself, in view from column 3 on.
  const DisparityLabeller teacher = [](const torch::Tensor& left, const torch::Tensor&) {
    return torch::full({left.size(0), 1, left.size(2), left.size(3)}, 3.0);
  };
  TrainingObjective objective(r, still_network(r), teacher);
  const TrainingBatch batch = noise_batch();
  const BatchLoss loss = objective(batch, 0);
  // The recipe's L_kd divides by every pixel (the paper's 1/N): the in-view share of the 3 px.
  ASSERT_EQ(r.loss.consistency_mean, MaskedMean::kOverAllPixels);
  EXPECT_NEAR(loss.valid_fraction, (kWidth - 3.0) / kWidth, 1e-2);
  const double expected =
      r.loss.disparity_weight * 3.0 * sequence_weight_sum() * loss.valid_fraction;
  EXPECT_NEAR(loss.total.item<double>(), expected, 1e-5);
  // Over the mask it is the 3 px themselves.
  const TrainingRecipe over_mask =
      recipe("sample-distill", {"teacher=unused.ckpt", "loss.consistency_mean=mask"});
  TrainingObjective masked(over_mask, still_network(over_mask), teacher);
  EXPECT_NEAR(masked(batch, 0).total.item<double>(),
              over_mask.loss.disparity_weight * 3.0 * sequence_weight_sum(), 1e-5);
}

// The released step 2: L_kd over the teacher's range, the left-right check deciding the skip alone.
TEST(TrainingObjective, TheReleasedDistillationTakesTheTeachersRangeAndSkipsByTheCheck) {
  const TrainingRecipe r =
      recipe("sample-distill", {"teacher=unused.ckpt", "loss.distillation_range_mask=true",
                                "loss.student_sees_both=false", "loss.min_valid_fraction=0.99"});
  // 3 px everywhere but 0 (out of range) in the first 8 rows.
  const DisparityLabeller teacher = [](const torch::Tensor& left, const torch::Tensor&) {
    torch::Tensor disparity = torch::full({left.size(0), 1, left.size(2), left.size(3)}, 3.0);
    disparity.narrow(2, 0, 8).zero_();
    return disparity;
  };
  TrainingObjective objective(r, still_network(r), teacher);
  const TrainingBatch batch = noise_batch();
  const BatchLoss loss = objective(batch, 0);
  // Every pixel in range counts, the three columns the check leaves out of view included.
  const double in_range = (kHeight - 8.0) / kHeight;
  EXPECT_NEAR(loss.total.item<double>(),
              r.loss.disparity_weight * 3.0 * sequence_weight_sum() * in_range, 1e-5);
  // The check still decides the skip: its share is below 0.99.
  EXPECT_LT(loss.valid_fraction, 0.99);
  EXPECT_TRUE(loss.skipped);
}

}  // namespace
}  // namespace rose::train
