#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "rose-bench: evaluate stereo predictors per weather split.\n"
      "Score one prediction (metrics), score a predictor over a catalog's clear pairs and their\n"
      "adverse renditions (run), fold the benchmarks of sharded runs together (merge), run a\n"
      "predictor on one pair (predict), list recorded benchmarks (list), and write tables,\n"
      "charts and pictures for papers (report). Run 'rose-bench <command> --help' for each "
      "command."};
  auto context = rose::tools::make_context("rose-bench", argc, argv);
  rose::tools::bench::add_metrics_command(app, context);
  rose::tools::bench::add_run_command(app, context);
  rose::tools::bench::add_merge_command(app, context);
  rose::tools::bench::add_predict_command(app, context);
  rose::tools::bench::add_list_command(app, context);
  rose::tools::bench::add_report_command(app, context);
  return rose::tools::run_tool(app, context, argc, argv);
}
