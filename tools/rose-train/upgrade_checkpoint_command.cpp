#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/error.h"
#include "rose/core/output_file.h"
#include "rose/model/checkpoint.h"
#include "rose/model/legacy_checkpoint.h"
#include "rose/train/training_status.h"

namespace rose::tools::train {

namespace {

// What --out may replace: a toolkit checkpoint of no training run (an earlier conversion). A
// run's checkpoints are its history and what it resumes from.
core::OutputKind earlier_converted_checkpoint() {
  return {"a toolkit checkpoint outside any training run's folder",
          [](const std::filesystem::path& path) -> std::string {
            if (!model::is_toolkit_checkpoint(path)) return "no toolkit checkpoint";
            const std::filesystem::path run = rose::train::run_folder_of(path);
            if (!run.empty()) return "a checkpoint of the training run in " + run.string();
            return "";
          }};
}

}  // namespace

void add_upgrade_checkpoint_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<model::CheckpointUpgradeRequest>();
  CLI::App* command = app.add_subcommand(
      "upgrade-checkpoint",
      "Convert checkpoints of earlier toolkits (format 1, LibTorch archives, which can carry "
      "TorchScript code) to the current data-only format, in place (atomically) or to --out. "
      "The old file is read by the toolkit's own reader: nothing in it runs. Files already in "
      "the current format are left as they are.");
  add_option_flags(*command, model::checkpoint_upgrade_request_options(), options);
  command->callback([options, &context] {
    if (!options->out.empty() && options->checkpoints.size() != 1)
      throw core::UsageError("--out takes one checkpoint, not " +
                             std::to_string(options->checkpoints.size()));
    // --out naming the checkpoint itself (not another link to its file) is an upgrade in place.
    std::error_code ec;
    if (!options->out.empty() &&
        std::filesystem::weakly_canonical(options->out, ec) !=
            std::filesystem::weakly_canonical(options->checkpoints.front(), ec))
      core::require_writable_output(options->out, "--out", options->force,
                                    earlier_converted_checkpoint());
    for (const std::string& file : options->checkpoints) {
      const std::filesystem::path target = options->out.empty() ? file : options->out;
      if (model::is_toolkit_checkpoint(file)) {
        const model::Checkpoint current = model::load_checkpoint(file);  // says what is wrong
        if (target != file) model::save_checkpoint(target, current);
        std::cout << file << ": already in the current format\n";
        continue;
      }
      const model::Checkpoint checkpoint = model::read_legacy_checkpoint(file);
      model::save_checkpoint(target, checkpoint);
      // The written file must read back as what was read.
      if (model::weights_hash(model::load_checkpoint(target).weights) !=
          model::weights_hash(checkpoint.weights))
        throw core::FileError(target, "the converted checkpoint does not read back as written");
      std::cout << file << ": upgraded to the current format"
                << (target != file ? " in " + target.string() : std::string()) << " ("
                << checkpoint.weights.size() << " tensors, " << checkpoint.network << ")\n";
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::train
