#pragma once

// The subcommands of rose-bench, one file each.

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "tool_support.h"

namespace rose::tools::bench {

void add_metrics_command(CLI::App& app, ToolContext& context);
void add_run_command(CLI::App& app, ToolContext& context);
void add_list_command(CLI::App& app, ToolContext& context);
void add_report_command(CLI::App& app, ToolContext& context);
void add_predict_command(CLI::App& app, ToolContext& context);
void add_merge_command(CLI::App& app, ToolContext& context);

// --param key=value texts as a map; a text without '=' is a UsageError.

}  // namespace rose::tools::bench
