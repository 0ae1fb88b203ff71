#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/output_file.h"
#include "rose/translate/rendition_export.h"

namespace rose::tools::synth {

void add_export_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<translate::ExportRequest>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write the done renditions for training code: jsonl (one object per line: sample_id, "
      "weather, severity, split_label, left, right, disparity, clear_left, clear_right), filelist "
      "('left right "
      "disparity' lines), or rose (the released RoSe code's folders: PATH/clear/... and "
      "PATH/<weather>/..., as links or copies).");
  add_option_flags(*command, translate::export_request_options(), options);
  command->callback([options, &context] {
    const translate::ExportFormat format = options->format;
    if (format != translate::ExportFormat::kRose)
      core::require_writable_output(options->out, "--out", options->force,
                                    translate::earlier_export(format));
    const auto catalog = open_catalog_to_read(options->db);
    const std::size_t count =
        translate::export_renditions(*catalog, format, options->out, options->copy);
    std::cout << "exported " << count << " renditions to " << options->out << '\n';
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
