#include "tool_support.h"

#include <filesystem>
#include <iostream>
#include <regex>
#include <sstream>

#include "rose/data/error.h"
#include "rose/data/version.h"

namespace rose::tools {

ToolContext make_context(const std::string& tool, int argc, char** argv) {
  ToolContext context;
  context.tool = tool;
  for (int i = 0; i < argc; ++i) context.command_line += (i ? " " : "") + std::string(argv[i]);
  return context;
}

std::string version_banner(const std::string& tool) {
  return tool + " " + rose::version() + " (git " + rose::git_revision() + ")";
}

int run_tool(CLI::App& app, ToolContext& context, int argc, char** argv) {
  app.set_version_flag("--version", version_banner(context.tool));
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
    return context.exit_code;
  } catch (const CLI::Success& success) {
    return app.exit(success);  // --help, --version
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return kExitUsage;
  } catch (const rose::data::UsageError& error) {
    std::cerr << context.tool << ": " << error.what() << "\nRun with --help for more information.\n";
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << context.tool << ": error: " << error.what() << '\n';
    return kExitFatal;
  }
}

std::unique_ptr<rose::data::Catalog> open_existing_catalog(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw rose::data::FileError(path, "no catalog here (create one with 'rose-synth index')");
  return std::make_unique<rose::data::Catalog>(path);
}

std::pair<int, int> parse_size(const std::string& text) {
  std::smatch match;
  if (!std::regex_match(text, match, std::regex(R"((\d+)x(\d+))")))
    throw rose::data::UsageError("size '" + text + "' is not WIDTHxHEIGHT (e.g. 1242x375)");
  const int width = std::stoi(match[1]);
  const int height = std::stoi(match[2]);
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw rose::data::UsageError("size '" + text + "' is out of range (16..16384 per side)");
  return {width, height};
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

RunOutcome run_recorded(rose::data::Catalog& catalog, const std::string& command,
                        const ToolContext& context, const nlohmann::json& options,
                        const std::function<RunOutcome(std::int64_t run_id)>& work) {
  const std::int64_t run = catalog.begin_run(command, context.command_line, options.dump());
  RunOutcome outcome;
  try {
    outcome = work(run);
  } catch (const std::exception& error) {
    catalog.finish_run(run, "failed", nlohmann::json{{"error", error.what()}}.dump());
    throw;
  }
  catalog.finish_run(run, outcome.had_failures ? "done_with_failures" : "done",
                     outcome.summary.dump());
  return outcome;
}

}  // namespace rose::tools
