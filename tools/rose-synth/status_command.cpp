#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/translate/rendition_report.h"

namespace rose::tools::synth {

void add_status_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "status",
      "Per output folder (a weather at one severity, or a network's weather): "
      "renditions done, failed, rejected, stale (made from files that changed since), "
      "missing (recorded, but a file is gone or of another size) and pending, and the "
      "median stereo-consistency score. Done counts what "
      "rose-bench would score.");
  add_catalog_option(*command, options->db);
  add_json_option(*command, options->json,
                  "{\"samples\": N, \"renditions\": {\"<folder>\": {\"weather\", \"severity\", "
                  "\"translator\", \"done\", \"failed\", \"rejected\", \"stale\", "
                  "\"missing\", \"pending\", "
                  "\"consistency_median\"}}}");
  command->callback([options, &context] {
    const auto catalog = open_catalog_to_read(options->db);
    const translate::SynthesisStatus status = translate::synthesis_status(*catalog);
    if (options->json) {
      std::cout << translate::to_json(status).dump(2) << '\n';
    } else {
      std::cout << status.samples << " clear samples\n"
                << std::left << std::setw(20) << "folder" << std::setw(9) << "severity"
                << std::setw(8) << "done" << std::setw(8) << "failed" << std::setw(10) << "rejected"
                << std::setw(7) << "stale" << std::setw(9) << "missing" << std::setw(9) << "pending"
                << "consistency (median)\n";
      for (const auto& [folder, counts] : status.folders) {
        const auto& median = counts.consistency_median;
        std::cout << std::setw(20) << folder << std::setw(9) << counts.severity << std::setw(8)
                  << counts.done << std::setw(8) << counts.failed << std::setw(10)
                  << counts.rejected << std::setw(7) << counts.stale << std::setw(9)
                  << counts.missing << std::setw(9) << counts.pending
                  << (median ? std::to_string(*median) : std::string("-")) << '\n';
      }
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
