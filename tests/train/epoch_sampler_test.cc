#include "rose/train/epoch_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rose/train/learning_rate.h"

namespace rose::train {
namespace {

TEST(EpochSampler, EveryEpochIsAPermutationAndEpochsDiffer) {
  const EpochSampler sampler(10, 7, 2);
  EXPECT_EQ(sampler.steps_per_epoch(), 5u);
  std::vector<std::size_t> first = sampler.permutation(0);
  std::vector<std::size_t> sorted = first;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(sorted[i], i);
  EXPECT_NE(first, sampler.permutation(1));
  EXPECT_EQ(first, EpochSampler(10, 7, 2).permutation(0));  // a function of the seed alone
}

TEST(EpochSampler, RanksShareOutTheBatchOfOneLargerProcess) {
  const EpochSampler single(9, 3, 4, 1);  // drops the last sample of each epoch
  const EpochSampler pair(9, 3, 2, 2);
  for (std::size_t step = 0; step < 5; ++step) {
    std::vector<std::size_t> joined = pair.batch(step, 0);
    const std::vector<std::size_t> second = pair.batch(step, 1);
    joined.insert(joined.end(), second.begin(), second.end());
    EXPECT_EQ(joined, single.batch(step, 0)) << "step " << step;
    const std::set<std::size_t> distinct(joined.begin(), joined.end());
    EXPECT_EQ(distinct.size(), 4u);
  }
  EXPECT_THROW(EpochSampler(3, 1, 2, 2), std::invalid_argument);
}

TEST(LearningRate, FollowsPyTorchsOneCycleWithCosineAnnealing) {
  // torch.optim.lr_scheduler.OneCycleLR(max_lr=2e-4, total_steps=100, pct_start=0.05,
  // anneal_strategy='cos', cycle_momentum=False), python3-torch 1.13.
  const std::vector<std::pair<int, double>> expected{
      {0, 8.000000000000005e-06},  {2, 0.00010400000000000001},  {4, 0.0002},
      {5, 0.00019994532595278967}, {50, 0.00010495875563382036}, {99, 7.999999999999999e-10}};
  for (const auto& [step, lr] : expected)
    EXPECT_NEAR(one_cycle_learning_rate(2e-4, 0.05, step, 100), lr, lr * 1e-9) << step;
}

TEST(LearningRate, FollowsPyTorchsOneCycleWithLinearAnnealingOverExtraSteps) {
  // The released pre-training: OneCycleLR(max_lr=2e-4, total_steps=100 + 100, pct_start=0.02,
  // anneal_strategy='linear', cycle_momentum=False), python3-torch 1.13, of which 100 steps run.
  const OneCycle cycle{2e-4, 0.02, 100 + 100, Anneal::kLinear};
  const std::vector<std::pair<int, double>> expected{{0, 8e-06},
                                                     {1, 7.2e-05},
                                                     {2, 0.000136},
                                                     {3, 0.0002},
                                                     {10, 0.00019285717142857143},
                                                     {50, 0.00015204100816326531},
                                                     {99, 0.00010204120816326532}};
  for (const auto& [step, lr] : expected)
    EXPECT_NEAR(one_cycle_learning_rate(cycle, step), lr, lr * 1e-9) << step;
  EXPECT_EQ(anneal_from_name("linear"), Anneal::kLinear);
  EXPECT_EQ(anneal_name(Anneal::kCosine), "cosine");
  EXPECT_THROW(anneal_from_name("step"), std::invalid_argument);
}

}  // namespace
}  // namespace rose::train
