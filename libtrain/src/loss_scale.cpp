#include "rose/train/loss_scale.h"

#include <stdexcept>

namespace rose::train {

namespace {

constexpr double kGrowthFactor = 2.0;
constexpr double kBackoffFactor = 0.5;

}  // namespace

LossScale::LossScale(double initial, int growth_interval)
    : scale_(initial), growth_interval_(growth_interval) {
  if (!(initial > 0) || growth_interval < 1)
    throw std::invalid_argument("a loss scale is positive and grows after one step or more");
}

bool LossScale::unscale(std::vector<torch::Tensor>& gradients) const {
  bool finite = true;
  for (torch::Tensor& gradient : gradients) {
    gradient.div_(scale_);
    finite = finite && torch::isfinite(gradient).all().item<bool>();
  }
  return finite;
}

void LossScale::update(bool finite) {
  if (!finite) {
    scale_ *= kBackoffFactor;
    finite_steps_ = 0;
  } else if (++finite_steps_ == growth_interval_) {
    scale_ *= kGrowthFactor;
    finite_steps_ = 0;
  }
}

nlohmann::json LossScale::to_json() const {
  return {
      {"scale", scale_}, {"growth_interval", growth_interval_}, {"finite_steps", finite_steps_}};
}

LossScale LossScale::from_json(const nlohmann::json& json) {
  try {
    LossScale state(json.at("scale").get<double>(), json.at("growth_interval").get<int>());
    state.finite_steps_ = json.at("finite_steps").get<int>();
    if (state.finite_steps_ < 0 || state.finite_steps_ >= state.growth_interval_)
      throw std::invalid_argument("its finite_steps is outside 0..growth_interval-1");
    return state;
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("a loss scale state is {scale, growth_interval, finite_steps}");
  }
}

}  // namespace rose::train
