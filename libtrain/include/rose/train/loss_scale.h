#pragma once

// fp16 training's dynamic loss scale, as torch.cuda.amp.GradScaler keeps it: the loss is
// multiplied by the scale before the backward pass, so that small gradients survive half
// precision, and the gradients are divided by it before clipping. A step whose gradients are not
// finite is skipped and the scale halved; after `growth_interval` finite steps in a row it
// doubles. Its state goes into the checkpoint, so that a resumed run scales as the run would have.

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <vector>

namespace rose::train {

class LossScale {
 public:
  explicit LossScale(double initial = 65536.0, int growth_interval = 2000);

  double scale() const { return scale_; }

  // Divides every gradient by the scale; whether all of them are finite (the step may be taken).
  bool unscale(std::vector<torch::Tensor>& gradients) const;
  // After a step that was taken (`finite`) or skipped.
  void update(bool finite);

  nlohmann::json to_json() const;
  // Throws std::invalid_argument when `json` is not a state to_json() wrote.
  static LossScale from_json(const nlohmann::json& json);

 private:
  double scale_;
  int growth_interval_;
  int finite_steps_ = 0;  // in a row, since the last change of the scale
};

}  // namespace rose::train
