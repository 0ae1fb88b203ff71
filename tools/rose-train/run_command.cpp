#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/torchscript/compute_device.h"
#include "rose/train/distributed.h"
#include "rose/train/trainer.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_run_request.h"
#include "rose/train/validation.h"

namespace rose::tools::train {

namespace fs = std::filesystem;

namespace {

// The run's folder: not a system or shared folder, not the folder of a catalog it reads, and apart
// from every dataset those catalogs index (checkpoints must not land among the clear data).
void require_training_folder(const fs::path& out, const rose::train::TrainingRecipe& recipe) {
  catalog::require_output_folder(out, "--out");
  const fs::path resolved = catalog::resolved_path(out);
  for (const fs::path& catalog : recipe.data.catalogs) {
    if (resolved == catalog::resolved_path(catalog).parent_path())
      throw core::UsageError("--out " + out.string() + " is the folder of the catalog " +
                             catalog.string() + "; give the run a folder of its own");
    std::error_code ec;
    if (fs::is_regular_file(catalog, ec))
      catalog::ProtectedRoots::of_catalog(catalog::Catalog(catalog)).check_disjoint(out, "--out");
  }
}

}  // namespace

void add_run_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<rose::train::TrainingRunRequest>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Train with a recipe of manifests/train: the step it names (pretrain, photometric, self, "
      "distill) over its catalogs, checkpoints in OUT/checkpoints and OUT/last.ckpt, progress in "
      "OUT/status.json and the catalog. Rerunning the same command resumes from OUT/last.ckpt. "
      "Under python3 -m torch.distributed.run --no_python, each process trains on its share of "
      "every batch and rank 0 writes (see docs/training.md for the launcher flags). Recipes, "
      "keys and losses: docs/training.md.");
  add_option_flags(*command, rose::train::training_run_request_options(), options);
  command->callback([options, &context] {
    const rose::train::TrainingRecipe recipe = options->recipe();
    const fs::path out = options->out_folder(recipe);
    require_training_folder(out, recipe);

    rose::train::TrainerOptions trainer_options;
    trainer_options.log = &std::cerr;
    trainer_options.quiet = options->quiet;
    trainer_options.stop_after = options->stop_after;
    trainer_options.averager = rose::train::averager_from_environment(
        std::cerr, torchscript::compute_device(recipe.device, "device"));
    const bool writes = rose::train::rank_from_environment() == 0;
    std::shared_ptr<rose::train::Validation> validation;
    if (recipe.validate_every > 0 && writes) {
      validation =
          std::make_shared<rose::train::Validation>(rose::train::validation_options(recipe));
      trainer_options.validate = [validation](std::shared_ptr<model::RoseNetworkImpl> network,
                                              bool enhance) {
        return validation->score(std::move(network), enhance);
      };
    }

    const auto work = [&](std::int64_t run_id) {
      trainer_options.run_id = run_id;
      rose::train::Trainer trainer(recipe, out, trainer_options);
      if (writes && !options->quiet && trainer.start_step() > 0)
        std::cerr << "resuming " << out.string() << " at step " << trainer.start_step() << '\n';
      const rose::train::TrainingStatus status = trainer.run();
      if (writes && !options->quiet)
        std::cerr << "step " << status.step << " of " << status.steps << ", loss " << status.loss
                  << "; checkpoint " << status.last_checkpoint << '\n';
      // Samples that could not be read were left out and recorded: exit 3, as a batch job does.
      return RunOutcome{status.skipped_examples > 0, rose::train::to_json(status)};
    };
    RunOutcome outcome;
    if (writes) {
      const auto catalog = open_existing_catalog(recipe.data.catalogs.front().string());
      outcome = run_recorded(*catalog, "train", context, recipe.to_json(), work);
    } else {
      outcome = work(0);
    }
    context.exit_code = outcome.had_failures ? kExitPartialFailure : kExitOk;
  });
}

}  // namespace rose::tools::train
