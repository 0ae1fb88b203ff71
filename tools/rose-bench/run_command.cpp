#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/eval/benchmark_request.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/predictor_registry.h"

namespace rose::tools::bench {

void add_run_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<eval::BenchmarkRequest>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Score a predictor on the catalog's pairs with ground truth, per split label: each "
      "sample's own weather ('clear', 'foggy', 'rainy', 'night', ...) and its renditions of "
      "weathers and rig corruptions ('syn-night', 'syn-fog', 'rig-vshift', ...). Counts per pair "
      "are recorded under --name; rerunning the same command resumes. Pairs that fail are "
      "recorded and listed; the exit code is then 3. With --shard i/N, each process scores its "
      "share on a copy of the catalog; 'rose-bench merge' folds the copies together.");
  add_option_flags(*command, eval::benchmark_request_options(), options);
  command->callback([options, &context] {
    eval::BenchmarkOptions benchmark = options->benchmark_options(&std::cerr);
    const auto predictor =
        eval::make_predictor(options->predictor, options->predictor_options(benchmark));

    const auto catalog = open_existing_catalog(options->db);
    eval::BenchmarkReport report;
    const nlohmann::json resolved = nlohmann::json::parse(eval::benchmark_options_json(benchmark));
    run_recorded(*catalog, "rose-bench run", context, resolved, [&](std::int64_t run) {
      benchmark.run_id = run;
      report = eval::run_benchmark(*catalog, *predictor, benchmark);
      for (const eval::BenchmarkFailure& failure : report.failures)
        std::cerr << "failed " << failure.label << " " << failure.path << ": " << failure.problem
                  << '\n';
      return RunOutcome{report.failed > 0, eval::run_summary(options->name, report)};
    });
    std::cout << "benchmark " << options->name << ": scored " << report.done << " pairs, "
              << report.failed << " failed, " << report.already_done << " already done";
    if (report.without_ground_truth)
      std::cout << ", " << report.without_ground_truth << " samples without ground truth skipped";
    std::cout << '\n';
    if (!report.missing_labels.empty())
      std::cerr << "warning: no pairs yet for " << report.missing_labels
                << " (see rose-synth status)\n";
    context.exit_code = report.failed ? kExitPartialFailure : kExitOk;
  });
}

}  // namespace rose::tools::bench
