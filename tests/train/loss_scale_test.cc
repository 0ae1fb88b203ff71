// fp16's dynamic loss scale: gradients divided back, overflowing steps skipped with a halved
// scale, growth after a run of finite steps, and a state that survives a checkpoint.

#include "rose/train/loss_scale.h"

#include <gtest/gtest.h>

#include <limits>

namespace rose::train {
namespace {

TEST(LossScale, UnscalesAndTellsAStepWhoseGradientsOverflowed) {
  const LossScale scale(8.0, 3);
  std::vector<torch::Tensor> gradients{torch::full({2}, 16.0), torch::full({1, 2}, 4.0)};
  EXPECT_TRUE(scale.unscale(gradients));
  EXPECT_TRUE(torch::equal(gradients[0], torch::full({2}, 2.0)));
  EXPECT_TRUE(torch::equal(gradients[1], torch::full({1, 2}, 0.5)));
  std::vector<torch::Tensor> overflowed{
      torch::ones({2}), torch::tensor({1.0f, std::numeric_limits<float>::infinity()})};
  EXPECT_FALSE(scale.unscale(overflowed));
  std::vector<torch::Tensor> not_a_number{torch::tensor({std::numeric_limits<float>::quiet_NaN()})};
  EXPECT_FALSE(scale.unscale(not_a_number));
}

TEST(LossScale, HalvesOnOverflowAndDoublesAfterItsGrowthInterval) {
  LossScale scale(8.0, 3);
  scale.update(true);
  scale.update(true);
  EXPECT_EQ(scale.scale(), 8.0);
  scale.update(true);
  EXPECT_EQ(scale.scale(), 16.0);
  scale.update(true);
  scale.update(false);  // the run of finite steps starts again
  EXPECT_EQ(scale.scale(), 8.0);
  scale.update(true);
  scale.update(true);
  EXPECT_EQ(scale.scale(), 8.0);

  const LossScale restored = LossScale::from_json(scale.to_json());
  LossScale copy = restored;
  copy.update(true);
  scale.update(true);
  EXPECT_EQ(copy.scale(), scale.scale());
  EXPECT_EQ(copy.scale(), 16.0);
  EXPECT_THROW(LossScale::from_json({{"scale", 2.0}}), std::invalid_argument);
  EXPECT_THROW(LossScale::from_json({{"scale", 2.0}, {"growth_interval", 3}, {"finite_steps", 3}}),
               std::invalid_argument);
  EXPECT_THROW(LossScale(0.0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace rose::train
