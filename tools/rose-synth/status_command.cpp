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
      "status", "Per weather: renditions done, failed, rejected and pending, and the median "
                "stereo-consistency score.");
  command->add_option("--db", options->db, "Catalog file")->required();
  command->add_flag("--json", options->json,
                    "{\"samples\": N, \"renditions\": {\"<weather>\": {\"done\", \"failed\", "
                    "\"rejected\", \"pending\", \"consistency_median\"}}}");
  command->callback([options, &context] {
    const auto catalog = open_existing_catalog(options->db);
    const nlohmann::json status = translate::synthesis_status(*catalog);
    if (options->json) {
      std::cout << status.dump(2) << '\n';
    } else {
      std::cout << status["samples"] << " clear samples\n"
                << std::left << std::setw(12) << "weather" << std::setw(8) << "done"
                << std::setw(8) << "failed" << std::setw(10) << "rejected" << std::setw(9)
                << "pending" << "consistency (median)\n";
      for (const auto& [weather, counts] : status["renditions"].items()) {
        const auto& median = counts["consistency_median"];
        std::cout << std::setw(12) << weather << std::setw(8) << counts["done"].get<long>()
                  << std::setw(8) << counts["failed"].get<long>() << std::setw(10)
                  << counts["rejected"].get<long>() << std::setw(9) << counts["pending"].get<long>()
                  << (median.is_null() ? std::string("-") : std::to_string(median.get<double>()))
                  << '\n';
      }
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
