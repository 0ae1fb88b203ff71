#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/eval/benchmark_request.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/evaluation_protocol.h"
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
    eval::BenchmarkOptions benchmark;
    benchmark.name = options->name;
    benchmark.predictor_spec = options->predictor;
    if (!options->suite.empty()) {
      benchmark.suite = eval::load_benchmark_suite(eval::find_benchmark_suite(options->suite));
      benchmark.selection = eval::suite_selection(
          *benchmark.suite,
          options->split.empty() ? std::nullopt : std::optional<std::string>(options->split));
      benchmark.scoring.max_disparity = benchmark.suite->max_disparity;
    } else if (!options->split.empty()) {
      benchmark.selection.splits = {options->split};
    }
    if (!options->dataset.empty()) benchmark.selection.dataset = options->dataset;
    if (!options->weather.empty()) {
      require_distinct(options->weather, "--weather");
      benchmark.selection.labels = options->weather;
      benchmark.require_labels = true;
    }
    if (options->max_disp > 0) benchmark.scoring.max_disparity = options->max_disp;
    benchmark.scoring.interpolate = !options->no_interpolate;
    benchmark.jobs = options->jobs;
    benchmark.force = options->force;
    benchmark.allow_seen = options->allow_seen;
    if (options->shard) benchmark.shard = *options->shard;
    benchmark.progress = options->quiet ? nullptr : &std::cerr;

    eval::PredictorOptions predictor_options;
    predictor_options.parameters = parse_parameters(options->params);
    if (benchmark.suite) {
      eval::EvaluationProtocol protocol;
      protocol.iterations = benchmark.suite->iterations;
      protocol.padding = benchmark.suite->padding;
      eval::apply_protocol(protocol, options->predictor, predictor_options.parameters);
    }
    predictor_options.max_disparity = benchmark.scoring.max_disparity;
    predictor_options.device = options->device;
    predictor_options.forward_limit_s = options->timeout;
    benchmark.predictor_parameters_json = nlohmann::json(predictor_options.parameters).dump();
    const auto predictor = eval::make_predictor(options->predictor, predictor_options);

    const auto catalog = open_existing_catalog(options->db);
    eval::BenchmarkReport report;
    const nlohmann::json resolved = nlohmann::json::parse(eval::benchmark_options_json(benchmark));
    run_recorded(*catalog, "rose-bench run", context, resolved, [&](std::int64_t run) {
      benchmark.run_id = run;
      report = eval::run_benchmark(*catalog, *predictor, benchmark);
      for (const eval::BenchmarkFailure& failure : report.failures)
        std::cerr << "failed " << failure.label << " " << failure.path << ": " << failure.problem
                  << '\n';
      return RunOutcome{report.failed > 0,
                        {{"benchmark", options->name},
                         {"items", report.items},
                         {"done", report.done},
                         {"failed", report.failed},
                         {"already_done", report.already_done},
                         {"without_ground_truth", report.without_ground_truth},
                         {"peak_memory_bytes", report.peak_memory_bytes}}};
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
