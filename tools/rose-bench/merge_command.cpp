#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/eval/benchmark_merge.h"

namespace rose::tools::bench {

void add_merge_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    std::vector<std::string> shards;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "merge",
      "Fold the benchmarks of shard catalogs (runs with --shard i/N, each on its own copy of the "
      "catalog) into one catalog: items and their counts, the predictions the report shows, the "
      "peak memory; only the benchmarks the shards ran as shards. Every shard is checked first; "
      "one run with another predictor, weights, scoring options or selection under the same "
      "name changes nothing and exits 4.");
  add_catalog_option(*command, options->db, "The catalog to merge into");
  add_shard_catalogs_option(*command, options->shards);
  command->callback([options, &context] {
    const auto catalog = open_existing_catalog(options->db);
    catalog->require_writable();
    const std::vector<std::filesystem::path> shards(options->shards.begin(), options->shards.end());
    const eval::BenchmarkMergeSummary summary = eval::merge_benchmark_shards(*catalog, shards);
    std::cout << "merged " << summary.items << " items of " << summary.benchmarks
              << " benchmarks from " << shards.size() << " shard catalogs";
    if (summary.failures_not_merged)
      std::cout << "; " << summary.failures_not_merged
                << " failures not merged (this catalog has those pairs done)";
    if (summary.skipped_benchmarks)
      std::cout << "; " << summary.skipped_benchmarks
                << " other benchmarks the copies hold were not run as shards and are left as "
                   "this catalog has them";
    std::cout << '\n';
    if (summary.unmatched)
      std::cerr << "warning: " << summary.unmatched
                << " items are of samples or renditions this catalog does not have as the shards "
                   "scored them (merge the synthesis shards first: rose-synth merge; a rendition "
                   "made again since is scored again by a run); not merged\n";
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::bench
