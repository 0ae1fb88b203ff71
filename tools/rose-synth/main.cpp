#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "rose-synth: turn clear stereo datasets into paired adverse-weather datasets.\n"
      "Index a dataset into a SQLite catalog, list what it holds, or render the built-in\n"
      "procedural street scene. Run 'rose-synth <command> --help' for each command."};
  auto context = rose::tools::make_context("rose-synth", argc, argv);
  rose::tools::synth::add_sample_command(app, context);
  rose::tools::synth::add_index_command(app, context);
  rose::tools::synth::add_list_command(app, context);
  rose::tools::synth::add_run_command(app, context);
  return rose::tools::run_tool(app, context, argc, argv);
}
