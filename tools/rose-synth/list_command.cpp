#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/data/catalog.h"
#include "rose/data/error.h"
#include "rose/data/sample_json.h"

namespace rose::tools::synth {

void add_list_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    std::string dataset;
    std::string split;
    std::string weather;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "list", "List the catalog's samples, optionally filtered, as a table or as JSON.");
  command->add_option("--db", options->db, "Catalog file (SQLite)")->required();
  command->add_option("--dataset", options->dataset, "Only this dataset (adapter name)");
  command->add_option("--split", options->split, "Only this split");
  command->add_option("--weather", options->weather, "Only this weather label");
  command->add_flag("--json", options->json,
                    "One JSON array of objects with the keys id, dataset, split, sequence, frame, "
                    "weather, left, right, disparity, width, height, calib, root");
  command->callback([options, &context] {
    const auto catalog = open_existing_catalog(options->db);
    data::SampleFilter filter;
    if (!options->dataset.empty()) filter.dataset = options->dataset;
    if (!options->split.empty()) filter.split = options->split;
    if (!options->weather.empty()) filter.weather = options->weather;
    const auto rows = catalog->samples(filter);
    if (options->json) {
      nlohmann::json array = nlohmann::json::array();
      for (const auto& row : rows) array.push_back(data::to_json(row));
      std::cout << array.dump(2) << '\n';
    } else {
      std::cout << std::left << std::setw(7) << "id" << std::setw(15) << "dataset"
                << std::setw(11) << "split" << std::setw(22) << "sequence" << std::setw(12)
                << "frame" << std::setw(8) << "weather" << std::setw(11) << "size" << "left\n";
      for (const auto& row : rows) {
        const auto& s = row.sample;
        std::cout << std::setw(7) << s.id << std::setw(15) << s.dataset << std::setw(11)
                  << s.split << std::setw(22) << (s.sequence.empty() ? "-" : s.sequence)
                  << std::setw(12) << s.frame << std::setw(8) << s.weather << std::setw(11)
                  << (std::to_string(s.width) + "x" + std::to_string(s.height)) << s.files.left
                  << '\n';
      }
      std::cerr << rows.size() << " samples\n";
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
