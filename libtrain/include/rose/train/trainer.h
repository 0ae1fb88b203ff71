#pragma once

// One training run: a recipe, an output folder, and the loop that takes the recipe's step from
// wherever the folder's last checkpoint left it to recipe.schedule.steps. Checkpoints are the
// toolkit's .ckpt (weights, config, optimiser state, step), written atomically as
// OUT/checkpoints/step-NNNNNN.ckpt with OUT/last.ckpt the newest; rerunning resumes from it and,
// on the CPU with one thread, gives the same parameters as a run that was never interrupted.

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "rose/catalog/training_log.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_status.h"

namespace rose::model {
class RoseNetworkImpl;
}

namespace rose::train {

class GradientAverager;

// A run whose loss or weights turned non-finite: it stops, keeping its last good checkpoint.
class DivergedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrainerOptions {
  std::ostream* log = nullptr;  // progress and messages; none when null
  bool quiet = false;
  // Scores the network on the validation split (in eval mode; AFEM when `enhance`, which is false
  // while its weights are initial) every recipe.validate_every steps; rose-train wires rose-bench's
  // scoring in here.
  std::function<std::vector<catalog::ValidationScore>(
      std::shared_ptr<model::RoseNetworkImpl> network, bool enhance)>
      validate;
  // The catalog's run that this training belongs to (0: none).
  std::int64_t run_id = 0;
  // Gradient all-reduce across processes; one process when null.
  std::shared_ptr<GradientAverager> averager;
  // Stop after this many updates in this process (tests of resuming); 0: run to the end.
  int stop_after = 0;
};

class Trainer {
 public:
  // Checks everything that can be checked before compute: the catalogs and their renditions, the
  // starting and teacher checkpoints against the network's configuration, and that `out_dir`
  // holds no run of another recipe. Throws FileError / MismatchError naming the file.
  Trainer(TrainingRecipe recipe, std::filesystem::path out_dir, TrainerOptions options = {});
  ~Trainer();

  // Trains to the end (or options.stop_after); returns the final status (as status.json).
  TrainingStatus run();

  int start_step() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rose::train
