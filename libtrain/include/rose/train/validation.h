#pragma once

// Validation while training: the network scored as rose-bench scores a predictor (the same pairs
// and split labels, the same metrics), per weather split label of the given catalog splits. The
// pairs are collected once; each call predicts them all with the current weights.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/training_log.h"
#include "rose/core/limits.h"
#include "rose/train/training_recipe.h"

namespace rose::model {
class RoseNetworkImpl;
}

namespace rose::train {

struct ValidationOptions {
  std::filesystem::path catalog;
  std::optional<std::string> dataset;
  std::vector<std::string> splits;      // empty: every split
  std::size_t max_pairs_per_label = 0;  // 0: every pair
  double holdout = 0.0;  // > 0: only the samples training holds out (validation_holdout.h)
  int iterations = core::kDefaultIterations;
  double max_disparity = 192;  // ground truth at or above is not scored
};

// The validation a recipe asks for: its first catalog and dataset, its validation splits (none
// given: the training split), pairs per label, holdout, iterations and the loss's disparity cap.
ValidationOptions validation_options(const TrainingRecipe& recipe);

class Validation {
 public:
  // Throws FileError naming the catalog when the splits have no pair with ground truth.
  explicit Validation(const ValidationOptions& options);
  ~Validation();

  std::size_t pairs() const;
  // EPE and Bad 3.0 (image mean, every ground-truth pixel) per split label.
  std::vector<catalog::ValidationScore> score(std::shared_ptr<model::RoseNetworkImpl> network,
                                              bool enhance = true) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rose::train
