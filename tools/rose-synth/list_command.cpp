#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "commands.h"
#include "rose/catalog/catalog.h"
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

nlohmann::json score_json(const std::optional<double>& score) {
  return score ? nlohmann::json(*score) : nlohmann::json();
}

// The renditions of the samples `filter` keeps (its weather is the rendition's), as a table or
// as JSON.
void list_renditions(catalog::Catalog& catalog, catalog::SampleFilter filter, bool json) {
  const std::optional<std::string> weather = filter.weather;
  filter.weather.reset();
  std::map<std::int64_t, catalog::CatalogSample> samples;
  for (auto& row : catalog.samples(filter)) samples.emplace(row.sample.id, std::move(row));
  std::vector<std::pair<catalog::RenditionRecord, const catalog::CatalogSample*>> rows;
  for (auto& rendition : catalog::RenditionStore(catalog).all(weather)) {
    const auto sample = samples.find(rendition.sample_id);
    if (sample != samples.end()) rows.emplace_back(std::move(rendition), &sample->second);
  }
  if (json) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& [r, sample] : rows)
      array.push_back({{"id", r.id},
                       {"sample_id", r.sample_id},
                       {"dataset", sample->sample.dataset},
                       {"split", sample->sample.split},
                       {"frame", sample->sample.frame},
                       {"weather", r.weather},
                       {"severity", r.severity},
                       {"split_label", r.split_label},
                       {"status", catalog::rendition_status_name(r.status)},
                       {"translator", r.translator},
                       {"translator_version", r.translator_version},
                       {"depth_source", r.depth_source},
                       {"consistency", score_json(r.consistency)},
                       {"pair_consistency", score_json(r.pair_consistency)},
                       {"view_consistency", score_json(r.view_consistency)},
                       {"output_root", r.output_root},
                       {"left", r.left_path},
                       {"right", r.right_path},
                       {"problem", r.problem}});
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
              << sample->sample.dataset << std::setw(12) << sample->sample.frame << std::setw(9)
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
    std::string dataset;
    std::string split;
    std::string weather;
    bool json = false;
    bool renditions = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "list", "List the catalog's samples, optionally filtered, as a table or as JSON.");
  command->add_option("--db", options->db, "Catalog file (SQLite)")->required();
  command->add_option("--dataset", options->dataset, "Only this dataset (adapter name)");
  command->add_option("--split", options->split, "Only this split");
  command->add_option("--weather", options->weather,
                      "Only this weather label (with --renditions: the rendition's weather)");
  command->add_flag("--renditions", options->renditions,
                    "List the renditions of the samples instead: weather, severity, split label, "
                    "status, translator, the consistency scores (of the scene-attached part, of "
                    "the pair as written, and of the views with their off-surface content: "
                    "docs/weather.md), left image");
  command->add_flag("--json", options->json,
                    "One JSON array of objects with the keys id, dataset, split, sequence, frame, "
                    "weather, left, right, disparity, width, height, calib, root (with "
                    "--renditions: id, sample_id, dataset, split, frame, weather, severity, "
                    "split_label, status, translator, translator_version, depth_source, "
                    "consistency, pair_consistency, view_consistency, output_root, left, right, "
                    "problem; a score is null where there is none)");
  command->callback([options, &context] {
    const auto catalog = open_catalog_to_read(options->db);
    catalog::SampleFilter filter;
    if (!options->dataset.empty()) filter.dataset = options->dataset;
    if (!options->split.empty()) filter.split = options->split;
    if (!options->weather.empty()) filter.weather = options->weather;
    if (options->renditions) {
      list_renditions(*catalog, filter, options->json);
      context.exit_code = kExitOk;
      return;
    }
    const auto rows = catalog->samples(filter);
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
    if (rows.empty() && filter.weather) {
      const auto renditions = catalog::RenditionStore(*catalog).all(filter.weather);
      if (!renditions.empty())
        std::cerr << "no sample has weather '" << *filter.weather << "', but " << renditions.size()
                  << " renditions do: add --renditions to list them\n";
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
