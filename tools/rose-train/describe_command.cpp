#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/train/recipe_fidelity.h"

namespace rose::tools::train {

void add_describe_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<rose::train::RecipeDescriptionRequest>();
  CLI::App* command = app.add_subcommand(
      "describe",
      "Every setting of a recipe beside the paper's value and the released script's, with where "
      "each says it (manifests/train/sources/fidelity.yaml), and which of the two the recipe "
      "follows: a Markdown table, as docs/recipes.md holds for every shipped recipe.");
  add_option_flags(*command, rose::train::recipe_description_request_options(), options);
  command->callback([options, &context] {
    std::cout << options->markdown();
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::train
