#pragma once

// The subcommands of rose-synth, one file each.

#include <CLI/CLI.hpp>

#include "tool_support.h"

namespace rose::tools::synth {

void add_sample_command(CLI::App& app, ToolContext& context);
void add_index_command(CLI::App& app, ToolContext& context);
void add_list_command(CLI::App& app, ToolContext& context);
void add_run_command(CLI::App& app, ToolContext& context);
void add_status_command(CLI::App& app, ToolContext& context);
void add_verify_command(CLI::App& app, ToolContext& context);
void add_export_command(CLI::App& app, ToolContext& context);
void add_preview_command(CLI::App& app, ToolContext& context);
void add_merge_command(CLI::App& app, ToolContext& context);

}  // namespace rose::tools::synth
