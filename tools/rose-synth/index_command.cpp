#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/catalog/index_request.h"
#include "rose/data/dataset_registry.h"

namespace rose::tools::synth {

void add_index_command(CLI::App& app, ToolContext& context) {
  auto request = std::make_shared<catalog::IndexRequest>();
  CLI::App* command = app.add_subcommand(
      "index",
      "Scan a dataset in its native layout and record its stereo pairs in the catalog (created "
      "if missing). Re-indexing is idempotent: unchanged files are skipped, changed files are "
      "re-read, vanished samples are removed. Bad samples are skipped with their reason, and "
      "samples already indexed are kept as they were when a file of theirs cannot be read; the "
      "exit code is then 3.");
  add_option_flags(*command, catalog::index_request_options(), request);
  command->callback([request, &context] {
    const auto adapter = data::make_dataset_adapter(request->dataset);  // unknown name: usage error
    const auto opened = open_catalog(request->db);
    catalog::Catalog& catalog = *opened;
    catalog::IndexReport report;
    run_recorded(catalog, "rose-synth index", context,
                 catalog::index_request_options().record(*request), [&](std::int64_t run) {
                   report = catalog::index_dataset(catalog, *adapter, request->root,
                                                   request->index_options(run, &std::cerr));
                   for (const data::ScanProblem& problem : report.skipped)
                     std::cerr << "skipped " << problem.path << ": " << problem.problem << '\n';
                   return RunOutcome{!report.skipped.empty(), catalog::to_json(report)};
                 });
    std::cout << request->dataset << " at " << request->root << ": " << report.scanned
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
