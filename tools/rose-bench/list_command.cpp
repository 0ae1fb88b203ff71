#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rose/catalog/benchmark_store.h"

namespace rose::tools::bench {

void add_list_command(CLI::App& app, ToolContext&) {
  struct Options {
    std::string db;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("list", "List the benchmarks recorded in a catalog, with their counts.");
  add_catalog_option(*command, options->db);
  add_json_option(*command, options->json, "One JSON array on stdout");
  command->callback([options] {
    const auto catalog = open_catalog_to_read(options->db);
    catalog::BenchmarkStore store(*catalog);
    nlohmann::json rows = nlohmann::json::array();
    for (const catalog::BenchmarkRecord& record : store.all()) {
      std::map<std::string, std::pair<int, int>> per_label;  // done, failed
      for (const auto& [key, item] : store.items(record.id)) {
        auto& counts = per_label[item.split_label];
        (item.status == catalog::ItemStatus::kDone ? counts.first : counts.second)++;
      }
      nlohmann::json splits = nlohmann::json::object();
      for (const auto& [label, counts] : per_label)
        splits[label] = {{"done", counts.first}, {"failed", counts.second}};
      rows.push_back({{"name", record.name},
                      {"predictor", record.predictor},
                      {"predictor_version", record.predictor_version},
                      {"created_at", record.created_at},
                      {"splits", splits}});
      if (!options->json) {
        std::cout << record.name << "  " << record.predictor << "  " << record.created_at << '\n';
        for (const auto& [label, counts] : per_label)
          std::cout << "  " << label << ": " << counts.first << " scored, " << counts.second
                    << " failed\n";
      }
    }
    if (options->json) std::cout << rows.dump() << '\n';
  });
}

}  // namespace rose::tools::bench
