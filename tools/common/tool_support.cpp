#include "tool_support.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "help_formatter.h"
#include "option_flags.h"
#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/core/freed_memory.h"
#include "rose/core/process_exit.h"
#include "rose/data/version.h"

namespace rose::tools {

namespace {

// A first argument that is neither an option nor a subcommand is a mistyped command: say so,
// rather than CLI11's "A subcommand is required".
void reject_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return;
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return;
  std::string names;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == first) return;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  throw rose::core::UsageError("unknown command '" + first + "' (commands: " + names + ")");
}

}  // namespace

ToolContext make_context(const std::string& tool, int argc, char** argv) {
  rose::core::retain_freed_memory();  // before the first large buffer; see freed_memory.h
  ToolContext context;
  context.tool = tool;
  context.program = argc > 0 ? argv[0] : tool;
  for (int i = 0; i < argc; ++i) context.command_line += (i ? " " : "") + std::string(argv[i]);
  return context;
}

std::string version_banner(const std::string& tool) {
  return tool + " " + rose::version() + " (git " + rose::git_revision() + ")";
}

namespace {

int parse_and_run(CLI::App& app, ToolContext& context, int argc, char** argv) {
  app.set_version_flag("--version", version_banner(context.tool));
  app.require_subcommand(1);
  use_wrapping_help(app);
  try {
    reject_unknown_command(app, argc, argv);
    app.parse(argc, argv);
    return context.exit_code;
  } catch (const CLI::Success& success) {
    return app.exit(success);  // --help, --version
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return kExitUsage;
  } catch (const rose::core::UsageError& error) {
    std::cerr << context.tool << ": " << error.what()
              << "\nRun with --help for more information.\n";
    return kExitUsage;
  } catch (const rose::core::MismatchError& error) {
    std::cerr << context.tool << ": error: " << error.what() << '\n';
    return kExitMismatch;
  } catch (const std::exception& error) {
    std::cerr << context.tool << ": error: " << error.what() << '\n';
    return kExitFatal;
  }
}

}  // namespace

int run_tool(CLI::App& app, ToolContext& context, int argc, char** argv) {
  return rose::core::finish_process(parse_and_run(app, context, argc, argv));
}

std::unique_ptr<rose::catalog::Catalog> open_catalog(const std::string& path) {
  return std::make_unique<rose::catalog::Catalog>(path);
}

std::unique_ptr<rose::catalog::Catalog> open_existing_catalog(const std::string& path) {
  rose::catalog::Catalog::require_existing(path);
  return open_catalog(path);
}

std::unique_ptr<rose::catalog::Catalog> open_catalog_to_read(const std::string& path) {
  return rose::catalog::Catalog::open_to_read(path);
}

CLI::Option* add_catalog_option(CLI::App& command, std::string& db, const std::string& help) {
  static const auto row = core::catalog_file_option(&Held<std::string>::value);
  return add_option_row(command, row, db)->description(help);
}

CLI::Option* add_json_option(CLI::App& command, bool& json, const std::string& help) {
  static const auto row = core::json_output_option(&Held<bool>::value, "");
  return add_option_row(command, row, json)->description(help);
}

CLI::Option* add_shard_catalogs_option(CLI::App& command, std::vector<std::string>& shards) {
  static const auto row = core::shard_catalogs_option(&Held<std::vector<std::string>>::value);
  return add_option_row(command, row, shards);
}

RunOutcome run_recorded(rose::catalog::Catalog& catalog, const std::string& command,
                        const ToolContext& context, const nlohmann::json& options,
                        const std::function<RunOutcome(std::int64_t run_id)>& work) {
  return catalog::run_recorded(catalog, command, context.command_line, options, work);
}

}  // namespace rose::tools
