#pragma once

// What `rose-train run` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs/training.md's table come from it. What the run records is its
// recipe (TrainingRecipe::to_json()), not this request.

#include <filesystem>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/train/training_recipe.h"

namespace rose::train {

struct TrainingRunRequest {
  std::string manifest;
  std::vector<std::string> overrides;  // key=value, as load_training_recipe takes them
  std::string out;                     // empty: runs/<recipe name>
  bool quiet = false;
  // Ends the process after this many updates, as a kill would (0: never): for tests of resuming.
  int stop_after = 0;

  // The manifest with the overrides applied, for running, its paths absolute so that the run
  // record and a resume do not depend on the folder the command was started from. Throws as
  // load_training_recipe does.
  TrainingRecipe recipe() const;
  // Where the run of `recipe` writes: out, or runs/<recipe name>.
  std::filesystem::path out_folder(const TrainingRecipe& recipe) const;
};
const core::OptionTable<TrainingRunRequest>& training_run_request_options();

}  // namespace rose::train
