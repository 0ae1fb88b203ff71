#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/core/error.h"
#include "rose/model/checkpoint.h"
#include "rose/model/legacy_checkpoint.h"

namespace rose::tools::train {

void add_upgrade_checkpoint_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::vector<std::string> checkpoints;
    std::string out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "upgrade-checkpoint",
      "Convert checkpoints of earlier toolkits (format 1, LibTorch archives, which can carry "
      "TorchScript code) to the current data-only format, in place (atomically) or to --out. "
      "The old file is read by the toolkit's own reader: nothing in it runs. Files already in "
      "the current format are left as they are.");
  command->add_option("checkpoints", options->checkpoints, "The .ckpt files")->required();
  command->add_option("--out", options->out,
                      "Where the converted checkpoint goes (one checkpoint only); default: over "
                      "the old file");
  command->callback([options, &context] {
    if (!options->out.empty() && options->checkpoints.size() != 1)
      throw core::UsageError("--out takes one checkpoint, not " +
                             std::to_string(options->checkpoints.size()));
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
