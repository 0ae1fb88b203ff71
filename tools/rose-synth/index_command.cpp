#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/data/dataset_registry.h"

namespace rose::tools::synth {

namespace {

std::string adapter_list() {
  std::string names;
  for (const std::string& name : data::dataset_adapter_names())
    names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

void add_index_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    std::string dataset;
    std::string root;
    std::string split;
    int jobs = 0;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "index",
      "Scan a dataset in its native layout and record its stereo pairs in the catalog (created "
      "if missing). Re-indexing is idempotent: unchanged files are skipped, changed files are "
      "re-read, vanished samples are removed. Bad samples are skipped with their reason, and "
      "samples already indexed are kept as they were when a file of theirs cannot be read; the "
      "exit code is then 3.");
  command->add_option("--db", options->db, "Catalog file (SQLite)")->required();
  command->add_option("--dataset", options->dataset, "Dataset layout: " + adapter_list())
      ->required();
  command->add_option("--root", options->root, "Dataset root folder")->required();
  command->add_option("--split", options->split, "Index only this split (e.g. training)");
  add_jobs_option(*command, options->jobs);
  command->add_flag("--quiet", options->quiet, "No progress output");
  command->callback([options, &context] {
    const auto adapter = data::make_dataset_adapter(options->dataset);  // unknown name: usage error
    const auto opened = open_catalog(options->db);
    catalog::Catalog& catalog = *opened;
    const nlohmann::json resolved = {{"dataset", options->dataset},
                                     {"root", options->root},
                                     {"split", options->split},
                                     {"jobs", options->jobs}};
    catalog::IndexReport report;
    run_recorded(catalog, "rose-synth index", context, resolved, [&](std::int64_t run) {
      catalog::IndexOptions index_options;
      if (!options->split.empty()) index_options.split = options->split;
      index_options.jobs = options->jobs;
      index_options.progress = options->quiet ? nullptr : &std::cerr;
      index_options.run_id = run;
      report = catalog::index_dataset(catalog, *adapter, options->root, index_options);
      for (const data::ScanProblem& problem : report.skipped)
        std::cerr << "skipped " << problem.path << ": " << problem.problem << '\n';
      return RunOutcome{!report.skipped.empty(),
                        {{"scanned", report.scanned},
                         {"added", report.added},
                         {"updated", report.updated},
                         {"unchanged", report.unchanged},
                         {"removed", report.removed},
                         {"kept", report.kept},
                         {"incomplete", report.incomplete},
                         {"skipped", report.skipped.size()}}};
    });
    std::cout << options->dataset << " at " << options->root << ": " << report.scanned
              << " samples scanned, " << report.added << " added, " << report.updated
              << " updated, " << report.unchanged << " unchanged, " << report.removed
              << " removed, " << report.skipped.size() - report.kept << " skipped";
    if (report.kept)
      std::cout << ", " << report.kept << " kept as they were (a file is unreadable or bad now)";
    if (report.incomplete) std::cout << "; the catalog was left unchanged";
    std::cout << '\n';
    context.exit_code = report.skipped.empty() ? kExitOk : kExitPartialFailure;
  });
}

}  // namespace rose::tools::synth
