// AdamW's state by parameter name: saved from one optimiser and put into a fresh one, the next
// step is the same to the bit; state that does not fit the network is refused naming the file.

#include "rose/train/optimizer_state.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "rose/core/error.h"

namespace rose::train {
namespace {

struct Tiny : torch::nn::Module {
  explicit Tiny(int hidden) {
    first = register_module("first", torch::nn::Linear(3, hidden));
    second = register_module("second", torch::nn::Linear(hidden, 1));
    frozen = register_parameter("frozen", torch::ones({2}), /*requires_grad=*/false);
  }
  torch::Tensor forward(const torch::Tensor& x) { return second(torch::tanh(first(x))); }
  torch::nn::Linear first{nullptr}, second{nullptr};
  torch::Tensor frozen;
};

void train_step(Tiny& network, torch::optim::AdamW& optimizer, int step) {
  torch::manual_seed(100 + step);
  const torch::Tensor x = torch::randn({8, 3});
  const torch::Tensor loss = (network.forward(x) - x.sum(1, true)).pow(2).mean();
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
}

torch::optim::AdamW make_optimizer(Tiny& network) {
  std::vector<torch::Tensor> tensors;
  for (const auto& [name, parameter] : trainable_parameters(network)) tensors.push_back(parameter);
  return torch::optim::AdamW(tensors, torch::optim::AdamWOptions(1e-2).weight_decay(1e-2));
}

void copy_weights(Tiny& from, Tiny& to) {
  torch::NoGradGuard no_grad;
  const auto source = from.named_parameters();
  for (auto& item : to.named_parameters()) item.value().copy_(source[item.key()]);
}

TEST(OptimizerState, TrainableParametersLeaveFrozenOnesOut) {
  Tiny network(4);
  std::vector<std::string> names;
  for (const auto& [name, parameter] : trainable_parameters(network)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"first.weight", "first.bias", "second.weight",
                                             "second.bias"}));
}

TEST(OptimizerState, ARestoredOptimiserTakesTheSameStepToTheBit) {
  Tiny original(4);
  torch::optim::AdamW optimizer = make_optimizer(original);
  EXPECT_TRUE(adamw_state(optimizer, trainable_parameters(original)).empty());  // no step yet
  for (int step = 0; step < 3; ++step) train_step(original, optimizer, step);
  const model::StateDict saved = adamw_state(optimizer, trainable_parameters(original));
  ASSERT_EQ(saved.size(), 12u);
  EXPECT_EQ(saved.at("first.weight|step").item<std::int64_t>(), 3);

  Tiny resumed(4);
  copy_weights(original, resumed);
  torch::optim::AdamW fresh = make_optimizer(resumed);
  restore_adamw_state(fresh, trainable_parameters(resumed), saved, "run/last.ckpt");
  train_step(original, optimizer, 3);
  train_step(resumed, fresh, 3);
  for (const auto& item : original.named_parameters())
    EXPECT_TRUE(torch::equal(item.value(), resumed.named_parameters()[item.key()])) << item.key();

  // Without the state, the same step lands elsewhere: the state is what carries the run on.
  Tiny restarted(4);
  copy_weights(original, restarted);
  torch::optim::AdamW empty = make_optimizer(restarted);
  train_step(original, optimizer, 4);
  train_step(restarted, empty, 4);
  EXPECT_FALSE(torch::equal(original.first->weight, restarted.first->weight));
}

TEST(OptimizerState, StateOfAnotherNetworkIsRefusedNamingTheFileAndTheParameters) {
  Tiny small(4);
  torch::optim::AdamW optimizer = make_optimizer(small);
  train_step(small, optimizer, 0);
  const model::StateDict saved = adamw_state(optimizer, trainable_parameters(small));
  Tiny wider(6);
  torch::optim::AdamW other = make_optimizer(wider);
  try {
    restore_adamw_state(other, trainable_parameters(wider), saved, "run/last.ckpt");
    FAIL() << "state of a narrower network was put into a wider one";
  } catch (const core::MismatchError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.path(), "run/last.ckpt");
    EXPECT_NE(message.find("optimiser state of first.weight has another shape"), std::string::npos)
        << message;
    EXPECT_EQ(message.find("second.bias"), std::string::npos) << message;  // it fits
  }
  model::StateDict partial = saved;
  partial.erase("second.bias|exp_avg_sq");
  EXPECT_THROW(restore_adamw_state(optimizer, trainable_parameters(small), partial, "x.ckpt"),
               core::MismatchError);
}

}  // namespace
}  // namespace rose::train
