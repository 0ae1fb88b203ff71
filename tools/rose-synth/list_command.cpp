#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/catalog_selection.h"
#include "rose/catalog/rendition_store.h"
#include "rose/catalog/sample_json.h"
#include "rose/core/error.h"

namespace rose::tools::synth {

namespace {

std::string consistency_text(const std::optional<double>& score) {
  if (!score) return "-";
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << *score;
  return text.str();
}

// "a, b, c": the keys of a JSON object, sorted as --json prints them.
std::string keys_of(const nlohmann::json& object) {
  std::string keys;
  for (const auto& [key, value] : object.items()) keys += (keys.empty() ? "" : ", ") + key;
  return keys;
}

// The renditions `selection` keeps, as a table or as JSON.
void list_renditions(catalog::Catalog& catalog, const catalog::CatalogSelection& selection,
                     bool json) {
  const std::vector<catalog::ListedRendition> rows = catalog::select_renditions(catalog, selection);
  if (json) {
    nlohmann::json array = nlohmann::json::array();
    for (const catalog::ListedRendition& row : rows) array.push_back(catalog::to_json(row));
    std::cout << array.dump(2) << '\n';
    return;
  }
  std::cout << std::left << std::setw(7) << "id" << std::setw(8) << "sample" << std::setw(15)
            << "dataset" << std::setw(12) << "frame" << std::setw(9) << "weather" << std::setw(9)
            << "severity" << std::setw(22) << "split label" << std::setw(10) << "status"
            << std::setw(14) << "translator" << std::setw(8) << "depth" << std::setw(12)
            << "consistency" << std::setw(9) << "pair" << std::setw(9) << "view"
            << "left\n";
  for (const auto& [r, sample] : rows)
    std::cout << std::setw(7) << r.id << std::setw(8) << r.sample_id << std::setw(15)
              << sample.sample.dataset << std::setw(12) << sample.sample.frame << std::setw(9)
              << r.weather << std::setw(9) << r.severity << std::setw(22) << r.split_label
              << std::setw(10) << catalog::rendition_status_name(r.status) << std::setw(14)
              << r.translator << std::setw(8) << (r.depth_source.empty() ? "-" : r.depth_source)
              << std::setw(12) << consistency_text(r.consistency) << std::setw(9)
              << consistency_text(r.pair_consistency) << std::setw(9)
              << consistency_text(r.view_consistency)
              << (r.left_path.empty() ? r.problem : r.left_path) << '\n';
  std::cerr << rows.size() << " renditions\n";
}

}  // namespace

void add_list_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    bool json = false;
    bool renditions = false;
  };
  auto options = std::make_shared<Options>();
  auto selection = std::make_shared<catalog::CatalogSelection>();
  CLI::App* command = app.add_subcommand(
      "list", "List the catalog's samples, optionally filtered, as a table or as JSON.");
  add_catalog_option(*command, options->db);
  add_option_flags(*command, catalog::catalog_selection_options(), selection);
  static const auto renditions_switch = core::switch_option(
      "renditions", &Held<bool>::value,
      "List the renditions of the samples instead: weather, severity, split label, status, "
      "translator, the consistency scores (of the scene-attached part, of the pair as written, "
      "and of the views with their off-surface content: docs/weather.md), left image");
  add_option_row(*command, renditions_switch, options->renditions);
  add_json_option(
      *command, options->json,
      "One JSON array of objects with the keys " +
          keys_of(catalog::to_json(catalog::CatalogSample{})) +
          " (with --renditions: " + keys_of(catalog::to_json(catalog::ListedRendition{})) +
          "; a score is null where there is none)");
  command->callback([options, selection, &context] {
    if (const std::optional<std::string> key = catalog::rendition_filter_in(*selection);
        key && !options->renditions)
      throw core::UsageError("--" + *key + " selects renditions: add --renditions");
    const auto catalog = open_catalog_to_read(options->db);
    if (options->renditions) {
      list_renditions(*catalog, *selection, options->json);
      context.exit_code = kExitOk;
      return;
    }
    const auto rows = catalog::select_samples(*catalog, *selection);
    if (options->json) {
      nlohmann::json array = nlohmann::json::array();
      for (const auto& row : rows) array.push_back(catalog::to_json(row));
      std::cout << array.dump(2) << '\n';
    } else {
      std::cout << std::left << std::setw(7) << "id" << std::setw(15) << "dataset" << std::setw(11)
                << "split" << std::setw(22) << "sequence" << std::setw(12) << "frame"
                << std::setw(8) << "weather" << std::setw(11) << "size"
                << "left\n";
      for (const auto& row : rows) {
        const auto& s = row.sample;
        std::cout << std::setw(7) << s.id << std::setw(15) << s.dataset << std::setw(11) << s.split
                  << std::setw(22) << (s.sequence.empty() ? "-" : s.sequence) << std::setw(12)
                  << s.frame << std::setw(8) << s.weather << std::setw(11)
                  << (std::to_string(s.width) + "x" + std::to_string(s.height)) << s.files.left
                  << '\n';
      }
      std::cerr << rows.size() << " samples\n";
    }
    if (rows.empty() && selection->weather) {
      const auto renditions = catalog::RenditionStore(*catalog).all(selection->weather);
      if (!renditions.empty())
        std::cerr << "no sample has weather '" << *selection->weather << "', but "
                  << renditions.size() << " renditions do: add --renditions to list them\n";
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
