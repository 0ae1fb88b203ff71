#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/data/earlier_outputs.h"
#include "rose/data/image_io.h"
#include "rose/translate/contact_sheet.h"

namespace rose::tools::synth {

void add_preview_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db, out;
    int samples = 4, width = 320;
    bool force = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "preview",
      "A labelled contact sheet (PNG): one row per sample, columns clear and each "
      "weather, with each rendition's consistency score.");
  command->add_option("--db", options->db, "Catalog file")->required();
  command->add_option("--out", options->out, "Output image, e.g. sheet.png")->required();
  command->add_option("--samples", options->samples, "Rows")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command->add_option("--cell-width", options->width, "Width of one cell in pixels")
      ->check(CLI::Range(32, 4096))
      ->capture_default_str();
  command->add_flag("--force", options->force,
                    "Replace an earlier picture at --out (never a dataset's file or a catalog)");
  command->callback([options, &context] {
    core::require_writable_output(options->out, "--out", options->force, data::earlier_picture());
    const auto catalog = open_catalog_to_read(options->db);
    std::vector<std::string> problems;
    const cv::Mat sheet =
        translate::make_contact_sheet(*catalog, options->samples, options->width, &problems);
    if (sheet.empty())
      throw core::FileError(options->db, "no renditions to preview (run 'rose-synth run' first)");
    catalog::ProtectedRoots::of_catalog(*catalog).check_writable(options->out);
    data::write_image(options->out, sheet);
    for (const std::string& problem : problems) std::cerr << "unreadable " << problem << '\n';
    std::cout << "wrote " << options->out << " (" << sheet.cols << "x" << sheet.rows << ")";
    if (!problems.empty()) std::cout << ", " << problems.size() << " images could not be read";
    std::cout << '\n';
    context.exit_code = problems.empty() ? kExitOk : kExitPartialFailure;
  });
}

}  // namespace rose::tools::synth
