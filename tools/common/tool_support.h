#pragma once

// What every rose-* tool shares: exit codes, the version banner, and the error boundary that turns
// exceptions into one clear message and the documented exit code.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/recorded_run.h"
#include "rose/core/shard.h"

namespace rose::tools {

enum ExitCode : int {
  kExitOk = 0,
  kExitFatal = 1,           // nothing useful could be done (bad root, unreadable catalog, ...)
  kExitUsage = 2,           // the command line is wrong
  kExitPartialFailure = 3,  // the job finished, but some items failed and were recorded
  kExitMismatch = 4,        // inputs read fine but do not fit (weights for another network)
};

struct ToolContext {
  std::string tool;          // "rose-synth"
  std::string program;       // as invoked ("build/tools/rose-synth"), for commands in hints
  std::string command_line;  // as typed, for the catalog's run records
  int exit_code = kExitOk;   // set by the subcommand that ran
};

// Also keeps freed memory in the process (rose/core/freed_memory.h), so call it before any work.
ToolContext make_context(const std::string& tool, int argc, char** argv);

// "rose-synth 0.1.0 (git 1a2b3c4d5e6f)".
std::string version_banner(const std::string& tool);

// Adds --version, parses, runs the chosen subcommand, and maps exceptions to exit codes:
// usage errors print the message and a hint to --help (2); file and other errors print
// "<tool>: error: <message>" (1). A process that left a forward running past --timeout ends here
// (rose/core/process_exit.h).
int run_tool(CLI::App& app, ToolContext& context, int argc, char** argv);

// Opens (or creates) a catalog; SQLite errors later in the process name this file.
std::unique_ptr<rose::catalog::Catalog> open_catalog(const std::string& path);
// Opens a catalog that must already exist (commands other than `index` never create one).
std::unique_ptr<rose::catalog::Catalog> open_existing_catalog(const std::string& path);
// Opens an existing catalog for a command that only reads it: nothing is written to the file,
// not even a migration.
std::unique_ptr<rose::catalog::Catalog> open_catalog_to_read(const std::string& path);

// --db FILE (required): the catalog a command reads or writes, described by `help`.
CLI::Option* add_catalog_option(CLI::App& command, std::string& db,
                                const std::string& help = "Catalog file (SQLite)");
// --json: the result as JSON on stdout, of the shape `help` says.
CLI::Option* add_json_option(CLI::App& command, bool& json, const std::string& help);
// The shard catalogs a merge folds in, by position (one or more).
CLI::Option* add_shard_catalogs_option(CLI::App& command, std::vector<std::string>& shards);

using catalog::RunOutcome;

// catalog::run_recorded with the tool's command line.
RunOutcome run_recorded(rose::catalog::Catalog& catalog, const std::string& command,
                        const ToolContext& context, const nlohmann::json& options,
                        const std::function<RunOutcome(std::int64_t run_id)>& work);

}  // namespace rose::tools
