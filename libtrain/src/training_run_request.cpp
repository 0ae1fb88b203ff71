#include "rose/train/training_run_request.h"

#include "rose/core/common_options.h"

namespace rose::train {

namespace fs = std::filesystem;

TrainingRecipe TrainingRunRequest::recipe() const {
  TrainingRecipe recipe = load_training_recipe(manifest, overrides);
  for (fs::path& catalog : recipe.data.catalogs) catalog = fs::absolute(catalog);
  if (recipe.init) recipe.init = fs::absolute(*recipe.init);
  if (recipe.teacher) recipe.teacher = fs::absolute(*recipe.teacher);
  return recipe;
}

fs::path TrainingRunRequest::out_folder(const TrainingRecipe& recipe) const {
  return out.empty() ? fs::path("runs") / recipe.name : fs::path(out);
}

const core::OptionTable<TrainingRunRequest>& training_run_request_options() {
  using Request = TrainingRunRequest;
  static const core::OptionTable<Request> table(
      "rose-train run",
      {
          recipe_manifest_option(&Request::manifest),
          recipe_overrides_option(&Request::overrides),
          core::text_option("out", &Request::out, "Output folder (default: runs/<recipe name>)")
              .value_shown_as("DIR"),
          core::quiet_option(&Request::quiet),
          core::non_negative_option("stop_after", &Request::stop_after,
                                    "Stop after this many updates (the run resumes later)")
              .hidden_from_help(),
      });
  return table;
}

}  // namespace rose::train
