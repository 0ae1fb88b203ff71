#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/data/earlier_outputs.h"
#include "rose/data/image_io.h"
#include "rose/translate/contact_sheet.h"

namespace rose::tools::synth {

void add_preview_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<translate::PreviewRequest>();
  CLI::App* command = app.add_subcommand(
      "preview",
      "A labelled contact sheet (PNG): one row per sample, columns clear and each "
      "weather, with each rendition's consistency score.");
  add_option_flags(*command, translate::preview_request_options(), options);
  command->callback([options, &context] {
    core::require_writable_output(options->out, "--out", options->force, data::earlier_picture());
    const auto catalog = open_catalog_to_read(options->db);
    std::vector<std::string> problems;
    const cv::Mat sheet =
        translate::make_contact_sheet(*catalog, options->samples, options->cell_width, &problems);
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
