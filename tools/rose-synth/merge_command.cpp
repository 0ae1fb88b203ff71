#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/catalog/rendition_store.h"

namespace rose::tools::synth {

void add_merge_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db;
    std::vector<std::string> shards;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "merge",
      "Fold the renditions of shard catalogs (runs with --shard i/N, each on its own copy "
      "of the catalog) into one catalog.");
  add_catalog_option(*command, options->db, "The catalog to merge into");
  add_shard_catalogs_option(*command, options->shards);
  command->callback([options, &context] {
    const auto catalog = open_existing_catalog(options->db);
    // Every shard opens (and is migrated) before any is merged, so a bad one changes nothing.
    for (const std::string& shard : options->shards) {
      catalog::Catalog::require_existing(shard);
      catalog::Catalog{shard};
    }
    std::size_t merged = 0;
    for (const std::string& shard : options->shards)
      merged += catalog::RenditionStore(*catalog).merge_shard(shard);
    std::cout << "merged " << merged << " renditions from " << options->shards.size()
              << " shard catalogs\n";
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
