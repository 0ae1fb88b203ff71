#include <iostream>
#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "rose/catalog/catalog.h"
#include "rose/data/dataset_manifest.h"
#include "rose/core/error.h"
#include "rose/eval/predictor_registry.h"
#include "rose/translate/synthesis_pipeline.h"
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
void require_depth_source(const translate::TranslatorFactory& translator, const std::string& depth) {
  if (!depth.empty()) return;
  std::string needing;
  for (const std::string& weather : translator.weathers)
    if (translator.make(weather)->needs_depth()) needing += (needing.empty() ? "" : ", ") + weather;
  if (needing.empty()) return;
  throw core::UsageError(
      "--depth: " + needing + " need the scene's depth and none is taken unasked: --depth sgbm "
      "(or raft-stereo:FILE, rose:FILE, ...) estimates it from the clear pair, for renditions to "
      "train on without labels; --depth gt takes the ground truth, whose depth then shapes the "
      "weather (test renditions)");
}

}  // namespace

void add_run_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string db, out, translator = "physics", params, format;
    core::Shard shard;
    std::vector<std::string> weather = {"night", "fog", "rain"};
    std::vector<std::string> sequences;
    std::string depth;  // none by default: a weather that needs depth is told where from
    std::vector<std::string> depth_params;
    std::string split, dataset, source_weather = "clear", device = "auto";
    double timeout = 600.0;
    bool stereo_fuse = false;
    std::size_t batch = 1;
    std::vector<std::string> set;
    int severity = 0, jobs = 0;
    std::uint64_t seed = 0;
    bool force = false, quiet = false;
    double max_inconsistency = 0.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Synthesise adverse-weather versions of every clear sample in the catalog: "
      "DIR/<weather>/<relative path of the clear file>, recorded with provenance, checksums and a "
      "stereo-consistency score. Resumable: rerun the same command after an interruption. Failed "
      "items are recorded and listed; the exit code is then 3.");
  command->add_option("--db", options->db, "Catalog file")->required();
  command->add_option("--out", options->out, "Output folder")->required();
  CLI::Option* weather_option =
      add_list_option(*command, "--weather", options->weather,
                      "Comma-separated weathers: night, fog, rain, snow, identity (physics), or "
                      "stereo-rig corruptions: rig-vshift, rig-rotation, rig-exposure, "
                      "rig-white-balance, rig-defocus, rig-delay (the built-in sample only; "
                      "docs/rig.md); the label of a torchscript translator's output (default: its "
                      "rose.json)")
          ->capture_default_str();
  command->add_option("--translator", options->translator, translate::translator_spec_help())
      ->capture_default_str();
  CLI::Option* batch_option =
      command->add_option("--batch", options->batch,
                          "Pairs per network forward (torchscript; default: by device, one view "
                          "per forward on the CPU, 4 pairs per forward on CUDA)")
          ->check(CLI::Range(std::size_t{1}, std::size_t{4096}));
  add_forward_timeout_option(*command, options->timeout);
  command->add_option("--device", options->device, "cpu, cuda or auto (torchscript)")
      ->check(CLI::IsMember({"cpu", "cuda", "auto"}))
      ->capture_default_str();
  command->add_flag("--stereo-fuse", options->stereo_fuse,
                    "torchscript: make the right view agree with the left one where the ground "
                    "truth says both see the same surface");
  command->add_option("--severity", options->severity,
                      "1-5 (0: each weather's default, 3); selects manifests/weather and "
                      "manifests/rig presets")
      ->check(CLI::Range(0, 5));
  command->add_option("--set", options->set, "Override a parameter: key=value (repeatable)");
  command->add_option("--params", options->params, "YAML file of key: value overrides");
  add_seed_option(*command, options->seed, "Global seed (0 to 2^64-1)");
  add_jobs_option(*command, options->jobs);
  command->add_flag("--force", options->force, "Redo finished items");
  CLI::Option* shard_option = add_shard_option(*command, options->shard);
  command->add_option("--format", options->format, "png or jpg (default: the input's format)");
  command->add_option("--max-inconsistency", options->max_inconsistency,
                      "Mark renditions whose consistency score exceeds this as rejected")
      ->check(positive_number());
  command->add_option("--depth", options->depth,
                      "Where the weathers that need depth (fog, rain, night, snow) take it from; "
                      "required for them, no default: a rose-bench predictor (sgbm, "
                      "raft-stereo:FILE, rose:FILE, dir:DIR, ...) that estimates it from the "
                      "clear pair, once per sample, cached in OUT/.depth, so no label reaches "
                      "the images (what the self-supervised training steps take), or gt, the "
                      "sample's ground truth (test renditions; rose-train refuses them unless "
                      "its recipe says rendition_depth: any)");
  command->add_option("--depth-param", options->depth_params,
                      "A parameter of the --depth predictor: key=value (repeatable)");
  command->add_option("--split", options->split, "Only samples of this split");
  command->add_option("--dataset", options->dataset, "Only samples of this dataset");
  add_list_option(*command, "--sequences", options->sequences,
                  "Only samples of these sequences (comma-separated); with --dataset, a name of "
                  "one of its manifest's sequence_lists (e.g. good_visibility) stands for its "
                  "sequences, so the renditions are those a recipe selecting it trains on");
  command->add_option("--source-weather", options->source_weather,
                      "Translate the samples with this weather label (e.g. DrivingStereo's sunny)")
      ->capture_default_str();
  command->add_flag("--quiet", options->quiet, "No progress output");
  command->callback([options, weather_option, shard_option, batch_option, &context] {
    translate::SynthesisOptions synthesis;
    synthesis.output_root = options->out;
    synthesis.batch = options->batch;
    translate::TranslatorRequest request;
    if (weather_option->count() || options->translator == "physics")
      request.weathers = options->weather;
    request.network.device = options->device;
    request.network.forward_limit_s = options->timeout;
    request.network.stereo_fuse = options->stereo_fuse;
    if (batch_option->count()) request.network.images_per_forward = static_cast<int>(2 * options->batch);
    request.warnings = &std::cerr;
    const translate::TranslatorFactory translator =
        translate::make_translator_factory(options->translator, request);
    synthesis.weathers = translator.weathers;
    synthesis.translator_name = translator.network_name;
    synthesis.make_translator = translator.make;
    if (!batch_option->count()) synthesis.batch = translator.preferred_batch;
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
    synthesis.shard_index = options->shard.index;
    synthesis.shard_count = options->shard.count;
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

    const auto opened = open_existing_catalog(options->db);
    catalog::Catalog& catalog = *opened;
    const nlohmann::json resolved = {
        {"out", options->out},
        {"weather", synthesis.weathers},
        {"severity", options->severity},
        {"overrides", synthesis.overrides},
        {"seed", options->seed},
        {"shard", shard_option->count() ? options->shard.text() : std::string()},
        {"format", options->format},
        {"max_inconsistency", options->max_inconsistency},
        {"batch", synthesis.batch},
        {"device", options->device},
        {"stereo_fuse", options->stereo_fuse},
        {"split", options->split},
        {"dataset", options->dataset},
        {"source_weather", options->source_weather},
        {"translator", options->translator},
        {"depth", options->depth},
        {"depth_params", options->depth_params},
        {"sequences", synthesis.filter.sequences}};
    translate::SynthesisReport report;
    run_recorded(catalog, "rose-synth run", context, resolved, [&](std::int64_t run) {
      synthesis.run_id = run;
      report = translate::run_synthesis(catalog, synthesis);
      for (const auto& failure : report.failures)
        std::cerr << "failed " << failure.weather << " " << failure.path << ": "
                  << failure.problem << '\n';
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
