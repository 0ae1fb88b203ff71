#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/catalog.h"
#include "rose/core/setting_text.h"
#include "rose/eval/predictor_registry.h"
#include "rose/translate/synthesis_pipeline.h"
#include "rose/translate/synthesis_request.h"
#include "rose/translate/translator_registry.h"

namespace rose::tools::synth {

namespace {

// The depth of a clear pair as `predictor` estimates it (one call at a time: network predictors
// are not thread-safe).
translate::DepthSource estimated_depth(const std::string& spec,
                                       const std::shared_ptr<eval::Predictor>& predictor) {
  translate::DepthSource depth;
  depth.name = spec;
  depth.version = predictor->id() + " " + predictor->version();
  auto lock = std::make_shared<std::mutex>();
  depth.estimate = [predictor, lock](const data::StereoFrame& clear, const std::string& left_path) {
    eval::PredictionInput input;
    input.image_path = left_path;
    input.left = clear.left;
    input.right = clear.right;
    input.size = clear.left.size();
    input.calibration = clear.calibration;
    std::lock_guard<std::mutex> hold(*lock);
    return predictor->predict(input).disparity;
  };
  return depth;
}

}  // namespace

void add_run_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<translate::SynthesisRequest>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Synthesise adverse-weather versions of every clear sample in the catalog: "
      "DIR/<weather>/<relative path of the clear file>, recorded with provenance, checksums and a "
      "stereo-consistency score. Resumable: rerun the same command after an interruption. Failed "
      "items are recorded and listed; the exit code is then 3.");
  add_option_flags(*command, translate::synthesis_request_options(), options);
  command->callback([options, &context] {
    const translate::TranslatorFactory translator = translate::make_translator_factory(
        options->translator, options->translator_request(&std::cerr));
    translate::SynthesisOptions synthesis = options->synthesis_options(translator, &std::cerr);
    std::shared_ptr<eval::Predictor> depth_predictor;
    if (options->estimates_depth()) {
      eval::PredictorOptions predictor_options;
      predictor_options.parameters =
          core::parse_assignments(options->depth_params, "--depth-param");
      predictor_options.device = options->device;
      predictor_options.forward_limit_s = options->timeout;
      depth_predictor = eval::make_predictor(options->depth, predictor_options);
      synthesis.depth = estimated_depth(options->depth, depth_predictor);
    }

    const auto opened = open_existing_catalog(options->db);
    catalog::Catalog& catalog = *opened;
    const nlohmann::json resolved =
        translate::synthesis_request_options().record(options->as_run(synthesis));
    translate::SynthesisReport report;
    run_recorded(catalog, "rose-synth run", context, resolved, [&](std::int64_t run) {
      synthesis.run_id = run;
      report = translate::run_synthesis(catalog, synthesis);
      for (const auto& failure : report.failures)
        std::cerr << "failed " << failure.weather << " " << failure.path << ": " << failure.problem
                  << '\n';
      return RunOutcome{report.failed > 0, translate::run_summary(report)};
    });
    std::cout << "synthesised " << report.done << " renditions, " << report.rejected
              << " rejected, " << report.failed << " failed, " << report.already_done
              << " already done, in " << options->out << '\n';
    if (report.missing_files > 0)
      std::cerr << "note: " << report.missing_files
                << " renditions recorded as done had lost a file (gone, or another size than "
                   "written) and were made again\n";
    if (report.without_later_instant > 0)
      std::cerr << "warning: " << report.without_later_instant
                << " pairs left out of the corruptions that render a later instant (rig-delay): "
                   "only the built-in sample can render one\n";
    context.exit_code = report.failed ? kExitPartialFailure : kExitOk;
  });
}

}  // namespace rose::tools::synth
