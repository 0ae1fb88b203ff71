#include <fstream>
#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/core/json_text.h"
#include "rose/core/output_file.h"
#include "rose/translate/rendition_export.h"

namespace rose::tools::synth {

namespace {

// The fields of a filelist line as the export writes them: separated by a space, a field with a
// space, a tab, a quote or a backslash quoted with backslash escapes.
std::vector<std::string> filelist_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, escaped = false, any = false;
  for (const char c : line) {
    if (escaped) {
      field.push_back(c);
      escaped = false;
    } else if (quoted && c == '\\') {
      escaped = true;
    } else if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any || !field.empty()) fields.push_back(field);
      field.clear();
      any = false;
    } else {
      field.push_back(c);
    }
  }
  if (any || !field.empty()) fields.push_back(field);
  return fields;
}

// What a jsonl or filelist export may replace: an earlier one, by its first line (an object with
// the export's keys; three fields whose first two are rendition files that exist), or an empty
// file (an export of no renditions).
core::OutputKind earlier_rendition_list(translate::ExportFormat format) {
  return {"an earlier export of renditions", [format](const std::filesystem::path& path) {
            std::ifstream in(path);
            std::string line;
            if (!std::getline(in, line) && in.eof()) return std::string();  // empty
            bool recognised = false;
            if (format == translate::ExportFormat::kJsonl) {
              const nlohmann::json first = core::parse_json_or_discarded(line);
              recognised = first.is_object() && first.contains("sample_id") &&
                           first.contains("left") && first.contains("clear_left");
            } else {
              const std::vector<std::string> fields = filelist_fields(line);
              std::error_code ec;
              recognised = fields.size() == 3 && std::filesystem::is_regular_file(fields[0], ec) &&
                           std::filesystem::is_regular_file(fields[1], ec);
            }
            return recognised ? std::string() : std::string("another program's file");
          }};
}

}  // namespace

void add_export_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db, format = "jsonl", out;
    bool copy = false, force = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write the done renditions for training code: jsonl (one object per line: sample_id, "
      "weather, severity, split_label, left, right, disparity, clear_left, clear_right), filelist "
      "('left right "
      "disparity' lines), or rose (the released RoSe code's folders: PATH/clear/... and "
      "PATH/<weather>/..., as links or copies).");
  command->add_option("--db", options->db, "Catalog file")->required();
  command->add_option("--format", options->format, "jsonl, filelist or rose")
      ->capture_default_str();
  command->add_option("--out", options->out, "Output file (jsonl, filelist) or folder (rose)")
      ->required();
  command->add_flag("--copy", options->copy, "rose format: copy files instead of linking them");
  command->add_flag("--force", options->force,
                    "jsonl, filelist: replace an earlier export at --out (never another file)");
  command->callback([options, &context] {
    const auto format = translate::export_format_from(options->format);
    if (format != translate::ExportFormat::kRose)
      core::require_writable_output(options->out, "--out", options->force,
                                    earlier_rendition_list(format));
    const auto catalog = open_catalog_to_read(options->db);
    const std::size_t count =
        translate::export_renditions(*catalog, format, options->out, options->copy);
    std::cout << "exported " << count << " renditions to " << options->out << '\n';
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
