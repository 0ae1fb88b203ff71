#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/catalog/catalog.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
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

// The ground truth shapes fog, rain and lights when it is their depth, so it is never taken
// unasked: a weather that needs depth needs --depth.
void require_depth_source(const translate::TranslatorFactory& translator,
                          const std::string& depth) {
  if (!depth.empty()) return;
  std::string needing;
  for (const std::string& weather : translator.weathers)
    if (translator.make(weather)->needs_depth()) needing += (needing.empty() ? "" : ", ") + weather;
  if (needing.empty()) return;
  throw core::UsageError(
      "--depth: " + needing +
      " need the scene's depth and none is taken unasked: --depth sgbm "
      "(or raft-stereo:FILE, rose:FILE, ...) estimates it from the clear pair, for renditions to "
      "train on without labels; --depth gt takes the ground truth, whose depth then shapes the "
      "weather (test renditions)");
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
    translate::SynthesisOptions synthesis;
    synthesis.output_root = options->out;
    translate::TranslatorRequest request;
    request.weathers = options->weather;
    if (request.weathers.empty() && options->translator == "physics")
      request.weathers = translate::default_physics_weathers();
    request.network.device = options->device;
    request.network.forward_limit_s = options->timeout;
    request.network.stereo_fuse = options->stereo_fuse;
    if (options->batch > 0)
      request.network.images_per_forward = static_cast<int>(2 * options->batch);
    request.warnings = &std::cerr;
    const translate::TranslatorFactory translator =
        translate::make_translator_factory(options->translator, request);
    synthesis.weathers = translator.weathers;
    synthesis.translator_name = translator.network_name;
    synthesis.make_translator = translator.make;
    synthesis.batch = options->batch > 0 ? options->batch : translator.preferred_batch;
    synthesis.severity = options->severity;
    if (!options->params.empty()) synthesis.overrides = translate::load_overrides(options->params);
    for (const std::string& text : options->set) {
      const auto [key, value] = translate::parse_override(text);
      synthesis.overrides[key] = value;
    }
    synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
    synthesis.seed = options->seed;
    synthesis.jobs = options->jobs;
    synthesis.force = options->force;
    if (options->shard) {
      synthesis.shard_index = options->shard->index;
      synthesis.shard_count = options->shard->count;
    }
    if (!options->format.empty()) synthesis.format = options->format;
    if (options->max_inconsistency > 0.0) synthesis.max_inconsistency = options->max_inconsistency;
    if (!options->split.empty()) synthesis.filter.split = options->split;
    if (!options->dataset.empty()) synthesis.filter.dataset = options->dataset;
    synthesis.filter.sequences =
        data::resolve_sequence_names(synthesis.filter.dataset, options->sequences);
    synthesis.filter.weather = options->source_weather;
    synthesis.progress = options->quiet ? nullptr : &std::cerr;
    require_depth_source(translator, options->depth);
    std::shared_ptr<eval::Predictor> depth_predictor;
    if (!options->depth.empty() && options->depth != "gt") {
      eval::PredictorOptions predictor_options;
      predictor_options.parameters = parse_parameters(options->depth_params, "--depth-param");
      predictor_options.device = options->device;
      predictor_options.forward_limit_s = options->timeout;
      depth_predictor = eval::make_predictor(options->depth, predictor_options);
      synthesis.depth = estimated_depth(options->depth, depth_predictor);
    } else if (!options->depth_params.empty()) {
      throw core::UsageError("--depth-param: --depth " +
                             (options->depth.empty() ? std::string("is not given and ") : "gt ") +
                             "takes no parameters");
    }
    // The record holds what the run used.
    options->weather = synthesis.weathers;
    options->batch = synthesis.batch;
    options->overrides = synthesis.overrides;
    options->sequences = synthesis.filter.sequences;

    const auto opened = open_existing_catalog(options->db);
    catalog::Catalog& catalog = *opened;
    const nlohmann::json resolved = translate::synthesis_request_options().record(*options);
    translate::SynthesisReport report;
    run_recorded(catalog, "rose-synth run", context, resolved, [&](std::int64_t run) {
      synthesis.run_id = run;
      report = translate::run_synthesis(catalog, synthesis);
      for (const auto& failure : report.failures)
        std::cerr << "failed " << failure.weather << " " << failure.path << ": " << failure.problem
                  << '\n';
      return RunOutcome{report.failed > 0,
                        {{"items", report.items},
                         {"done", report.done},
                         {"rejected", report.rejected},
                         {"failed", report.failed},
                         {"already_done", report.already_done},
                         {"missing_files", report.missing_files},
                         {"without_later_instant", report.without_later_instant}}};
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
