#pragma once

// A recipe laid beside what the paper and the released scripts say of each setting
// (manifests/train/sources/fidelity.yaml): per key the recipe's value, the paper's and the released
// script's with their sources, and which of the two the recipe follows. `rose-train describe`
// prints it; docs/recipes.md is its output for every shipped recipe.

#include <filesystem>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/train/training_recipe.h"

namespace rose::train {

struct FidelityRow {
  std::string key;     // of the resolved recipe, dotted below a section: "loss.tau"
  std::string recipe;  // its value as text; "(from init)" where a network comes from a start
  std::string paper, paper_source;        // empty: the paper is silent
  std::string released, released_source;  // empty: the released scripts do not set it
  // "paper and released", "paper", "released", "neither", or "" when neither says anything.
  std::string follows;
  std::string toolkit, released_gap;  // the documented reasons a recipe departs (fidelity.yaml)
};

// The rows of the recipe's step (the photometric baseline takes step 1's), by key.
// Throws FileError naming the table for a malformed one, or one naming a key no recipe has.
std::vector<FidelityRow> describe_recipe(const TrainingRecipe& recipe,
                                         const std::filesystem::path& table);

// manifests/train/sources/fidelity.yaml.
std::filesystem::path default_fidelity_table();

// The rows as a Markdown table under "## NAME" (what docs/recipes.md holds per recipe).
std::string fidelity_markdown(const std::string& name, const std::vector<FidelityRow>& rows);

// What `rose-train describe` is asked, as an option table (rose/core/option_table.h).
struct RecipeDescriptionRequest {
  std::string manifest;
  std::vector<std::string> overrides;  // key=value, as load_training_recipe takes them
  std::string table;                   // empty: default_fidelity_table()

  // The recipe's rows as fidelity_markdown writes them. Throws as load_training_recipe (every key
  // checked, but not what a run needs besides) and describe_recipe do.
  std::string markdown() const;
};
const core::OptionTable<RecipeDescriptionRequest>& recipe_description_request_options();

}  // namespace rose::train
