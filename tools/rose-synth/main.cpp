#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "rose-synth: turn clear stereo datasets into paired adverse-weather datasets.\n"
      "Index a dataset into a SQLite catalog, synthesise night / fog / rain versions of its\n"
      "pairs, check and export them, or render the built-in procedural street scene.\n"
      "Run 'rose-synth <command> --help' for each command."};
  auto context = rose::tools::make_context("rose-synth", argc, argv);
  rose::tools::synth::add_sample_command(app, context);
  rose::tools::synth::add_index_command(app, context);
  rose::tools::synth::add_list_command(app, context);
  rose::tools::synth::add_run_command(app, context);
  rose::tools::synth::add_status_command(app, context);
  rose::tools::synth::add_verify_command(app, context);
  rose::tools::synth::add_export_command(app, context);
  rose::tools::synth::add_preview_command(app, context);
  rose::tools::synth::add_merge_command(app, context);
  return rose::tools::run_tool(app, context, argc, argv);
}
