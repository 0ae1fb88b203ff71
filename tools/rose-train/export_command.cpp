#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/error.h"
#include "rose/model/checkpoint.h"
#include "rose/model/checkpoint_export.h"
#include "rose/model/training_record.h"

namespace rose::tools::train {

void add_export_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<model::CheckpointExportRequest>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a checkpoint's network as the official Python code holds it, in PyTorch's zip "
      "format (torch.load reads it): 'released' is the released RoSe code's training checkpoint "
      "({'model': state_dict}, its key names), 'raft-stereo' the official RAFT-Stereo state dict "
      "('module.' names). The network configuration and what its training saw go inside it "
      "(the record rose.json, which torch.load ignores) and beside it as FILE.json; rose-bench "
      "reads them back: rose:FILE.pth predicts what the checkpoint predicts.");
  add_option_flags(*command, model::checkpoint_export_request_options(), options);
  command->callback([options, &context] {
    const model::Checkpoint checkpoint = model::load_checkpoint(options->checkpoint);
    const model::ExportLayout layout = options->layout;
    const model::ExportSummary summary =
        model::write_export(checkpoint, layout, options->out, options->checkpoint, options->force);
    std::cout << options->out << ": " << summary.entries << " state-dict entries ("
              << model::export_layout_name(layout) << " layout";
    if (summary.placeholders > 0)
      std::cout << "; " << summary.placeholders
                << " of them zeros for Depth Anything decoder parts RoSe never runs";
    std::cout << "), configuration in " << model::export_description_path(options->out).string()
              << '\n';
    const auto provenance = model::training_record_of(checkpoint).modules;
    if (layout == model::ExportLayout::kReleasedRose && provenance &&
        model::has_initial_weights(*provenance, "enhance_block"))
      std::cerr << "warning: AFEM's weights (enhance_block) are initial, nothing trained them; "
                   "rose-bench predicts without it, the released code's forward runs it\n";
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::train
