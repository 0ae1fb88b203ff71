#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/translate/rendition_export.h"

namespace rose::tools::synth {

void add_export_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db, format = "jsonl", out;
    bool copy = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write the done renditions for training code: jsonl (one object per line: sample_id, "
      "weather, severity, split_label, left, right, disparity, clear_left, clear_right), filelist ('left right "
      "disparity' lines), or rose (the released RoSe code's folders: PATH/clear/... and "
      "PATH/<weather>/..., as links or copies).");
  command->add_option("--db", options->db, "Catalog file")->required();
  command->add_option("--format", options->format, "jsonl, filelist or rose")->capture_default_str();
  command->add_option("--out", options->out, "Output file (jsonl, filelist) or folder (rose)")
      ->required();
  command->add_flag("--copy", options->copy, "rose format: copy files instead of linking them");
  command->callback([options, &context] {
    const auto format = translate::export_format_from(options->format);
    const auto catalog = open_catalog_to_read(options->db);
    const std::size_t count =
        translate::export_renditions(*catalog, format, options->out, options->copy);
    std::cout << "exported " << count << " renditions to " << options->out << '\n';
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
