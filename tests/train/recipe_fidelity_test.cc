#include "rose/train/recipe_fidelity.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_recipes() {
  std::vector<fs::path> recipes;
  for (const auto& entry : fs::directory_iterator(data::default_manifest_folder() / "train"))
    if (entry.path().extension() == ".yaml") recipes.push_back(entry.path());
  std::sort(recipes.begin(), recipes.end());
  return recipes;
}

std::vector<FidelityRow> rows_of(const fs::path& manifest) {
  return describe_recipe(load_training_recipe(manifest, {}, /*for_running=*/false),
                         default_fidelity_table());
}

// docs/recipes.md is `rose-train describe` of every shipped recipe: a recipe changed without its
// table, or a table changed without its recipe, fails here.
TEST(RecipeFidelity, TheDocumentedTablesAreWhatDescribePrints) {
  const std::string documented =
      testing::read_bytes(data::default_manifest_folder().parent_path() / "docs" / "recipes.md");
  std::size_t count = 0;
  for (const fs::path& manifest : shipped_recipes()) {
    const TrainingRecipe recipe = load_training_recipe(manifest, {}, false);
    const std::string table = fidelity_markdown(recipe.name, rows_of(manifest));
    EXPECT_NE(documented.find(table), std::string::npos)
        << manifest << ": docs/recipes.md does not hold\n"
        << table << "(regenerate it: scripts/describe_recipes > docs/recipes.md)";
    ++count;
  }
  EXPECT_GE(count, 20u);
}

// The paper-scale recipes are what they are called: a *-released recipe takes the released
// script's value wherever the script sets one; every other one the paper's wherever the paper
// gives one and, where the paper is silent, the released script's; unless the table says why not
// (toolkit, released_gap).
TEST(RecipeFidelity, PaperScaleRecipesFollowTheirSource) {
  std::size_t checked = 0;
  for (const fs::path& manifest : shipped_recipes()) {
    const std::string name = manifest.stem().string();
    if (name.rfind("sample-", 0) == 0) continue;  // the sample's scale, by design
    const bool released = name.find("-released") != std::string::npos;
    for (const FidelityRow& row : rows_of(manifest)) {
      if (row.recipe == "(from init)") continue;
      if (released && !row.released.empty()) {
        EXPECT_TRUE(row.follows == "released" || row.follows == "paper and released" ||
                    !row.released_gap.empty())
            << name << " " << row.key << " = " << row.recipe << ", released " << row.released;
      }
      if (!released && !row.paper.empty()) {
        EXPECT_TRUE(row.follows == "paper" || row.follows == "paper and released" ||
                    !row.toolkit.empty())
            << name << " " << row.key << " = " << row.recipe << ", paper " << row.paper;
      }
      if (!released && row.paper.empty() && !row.released.empty()) {
        EXPECT_TRUE(row.follows == "released" || !row.toolkit.empty())
            << name << " " << row.key << " = " << row.recipe << ", paper silent, released "
            << row.released;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 100u);
  // The toolkit's own smoothness scale is named as such beside the paper's and the released one.
  for (const FidelityRow& row :
       rows_of(data::default_manifest_folder() / "train" / "drivingstereo-self.yaml"))
    if (row.key == "loss.smoothness_scale") {
      EXPECT_EQ(row.recipe, "width");
      EXPECT_EQ(row.follows, "neither");
      EXPECT_NE(row.toolkit, "");
    }
}

TEST(RecipeFidelity, AMalformedTableIsNamed) {
  testing::TemporaryFolder folder;
  const TrainingRecipe recipe = load_training_recipe(
      data::default_manifest_folder() / "train" / "sample-self.yaml", {}, false);
  testing::write_text(folder / "t.yaml", "self:\n  lr: {paper: 1, paper_sauce: x}\n");
  EXPECT_THROW(describe_recipe(recipe, folder / "t.yaml"), core::FileError);
  testing::write_text(folder / "t.yaml", "self:\n  learning_rate: {paper: 1}\n");
  try {
    describe_recipe(recipe, folder / "t.yaml");
    FAIL() << "a key no recipe has";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("learning_rate"), std::string::npos);
  }
  testing::write_text(folder / "t.yaml", "pretrain:\n  lr: {paper: 1}\n");
  EXPECT_THROW(describe_recipe(recipe, folder / "t.yaml"), core::FileError);  // no self rows
}

}  // namespace
}  // namespace rose::train
