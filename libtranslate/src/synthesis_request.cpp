#include "rose/translate/synthesis_request.h"

#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/core/text_list.h"
#include "rose/data/dataset_manifest.h"
#include "rose/translate/translator.h"
#include "rose/translate/translator_registry.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {

namespace {

using Request = SynthesisRequest;

std::string weather_help() {
  std::vector<std::string> weathers, corruptions;
  for (const std::string& name : physics_weathers())
    (name.rfind("rig-", 0) == 0 ? corruptions : weathers).push_back(name);
  return "Comma-separated weathers (default: " + core::joined(default_physics_weathers()) +
         "): physics " + core::joined(weathers) + ", or the stereo-rig corruptions " +
         core::joined(corruptions) +
         " (the built-in sample only; docs/rig.md); the label of a "
         "torchscript translator's output (default: its rose.json)";
}

}  // namespace

std::vector<std::string> default_physics_weathers() { return {"night", "fog", "rain"}; }

TranslatorRequest SynthesisRequest::translator_request(std::ostream* warnings) const {
  TranslatorRequest request;
  request.weathers = weather;
  if (request.weathers.empty() && translator == "physics")
    request.weathers = default_physics_weathers();
  request.network.device = device;
  request.network.forward_limit_s = timeout;
  request.network.stereo_fuse = stereo_fuse;
  if (batch > 0) request.network.images_per_forward = static_cast<int>(2 * batch);
  request.warnings = warnings;
  return request;
}

SynthesisOptions SynthesisRequest::synthesis_options(const TranslatorFactory& factory,
                                                     std::ostream* progress) const {
  SynthesisOptions synthesis;
  synthesis.output_root = out;
  synthesis.weathers = factory.weathers;
  synthesis.translator_name = factory.network_name;
  synthesis.make_translator = factory.make;
  synthesis.batch = batch > 0 ? batch : factory.preferred_batch;
  synthesis.severity = severity;
  if (!params.empty()) synthesis.overrides = load_overrides(params);
  for (const std::string& text : set) {
    const auto [key, value] = parse_override(text);
    synthesis.overrides[key] = value;
  }
  synthesis.preset_folders = preset_folders(data::default_manifest_folder());
  synthesis.seed = seed;
  synthesis.jobs = jobs;
  synthesis.force = force;
  if (shard) {
    synthesis.shard_index = shard->index;
    synthesis.shard_count = shard->count;
  }
  if (!format.empty()) synthesis.format = format;
  if (max_inconsistency > 0.0) synthesis.max_inconsistency = max_inconsistency;
  if (!split.empty()) synthesis.filter.split = split;
  if (!dataset.empty()) synthesis.filter.dataset = dataset;
  synthesis.filter.sequences = data::resolve_sequence_names(synthesis.filter.dataset, sequences);
  synthesis.filter.weather = source_weather;
  synthesis.progress = quiet ? nullptr : progress;
  // The ground truth shapes fog, rain and lights when it is their depth, so it is never taken
  // unasked: a weather that needs depth needs --depth.
  if (depth.empty()) {
    std::string needing;
    for (const std::string& name : factory.weathers)
      if (factory.make(name)->needs_depth()) needing += (needing.empty() ? "" : ", ") + name;
    if (!needing.empty())
      throw core::UsageError(
          "--depth: " + needing +
          " need the scene's depth and none is taken unasked: --depth sgbm "
          "(or raft-stereo:FILE, rose:FILE, ...) estimates it from the clear pair, for renditions "
          "to train on without labels; --depth gt takes the ground truth, whose depth then shapes "
          "the weather (test renditions)");
  }
  if (!estimates_depth() && !depth_params.empty())
    throw core::UsageError("--depth-param: --depth " +
                           (depth.empty() ? std::string("is not given and ") : "gt ") +
                           "takes no parameters");
  return synthesis;
}

SynthesisRequest SynthesisRequest::as_run(const SynthesisOptions& synthesis) const {
  SynthesisRequest run = *this;
  run.weather = synthesis.weathers;
  run.batch = synthesis.batch;
  run.overrides = synthesis.overrides;
  run.sequences = synthesis.filter.sequences;
  return run;
}

nlohmann::json run_summary(const SynthesisReport& report) {
  return {{"items", report.items},
          {"done", report.done},
          {"rejected", report.rejected},
          {"failed", report.failed},
          {"already_done", report.already_done},
          {"missing_files", report.missing_files},
          {"without_later_instant", report.without_later_instant}};
}

const core::OptionTable<SynthesisRequest>& synthesis_request_options() {
  static const core::OptionTable<Request> table(
      "rose-synth run",
      {
          core::catalog_file_option(&Request::db),
          core::text_option("out", &Request::out, "Output folder").required_option(),
          core::list_option("weather", &Request::weather, weather_help()),
          core::text_option("translator", &Request::translator, translator_spec_help()),
          core::number_option<Request, std::size_t>(
              "batch", &Request::batch, 1, 4096,
              "Pairs per network forward (torchscript; default: by device, one view per forward "
              "on the CPU, 4 pairs per forward on CUDA)")
              .showing_default(""),
          core::forward_timeout_option(&Request::timeout),
          core::device_option(&Request::device, "torchscript translators"),
          core::switch_option("stereo_fuse", &Request::stereo_fuse,
                              "torchscript: make the right view agree with the left one where the "
                              "ground truth says both see the same surface"),
          core::number_option("severity", &Request::severity, 0, 5,
                              "1-5 (0: each weather's default, 3); selects manifests/weather and "
                              "manifests/rig presets"),
          core::text_option("params", &Request::params, "YAML file of key: value overrides")
              .not_recorded(),
          core::repeated_option("set", &Request::set,
                                "Override a parameter: key=value (repeatable)")
              .not_recorded(),
          core::resolved_value<Request>(
              "overrides",
              [](const Request& request) { return nlohmann::json(request.overrides); }),
          core::seed_option(&Request::seed, "Global seed (0 to 2^64-1)"),
          core::jobs_option(&Request::jobs),
          core::switch_option("force", &Request::force, "Redo finished items").not_recorded(),
          core::shard_option(&Request::shard),
          core::choice_option("format", &Request::format, {"png", "jpg"},
                              "png or jpg (default: the input's format)"),
          core::positive_option("max_inconsistency", &Request::max_inconsistency,
                                "Mark renditions whose consistency score exceeds this as rejected")
              .showing_default(""),
          core::text_option(
              "depth", &Request::depth,
              "Where the weathers that need depth (fog, rain, night, snow) take it from; required "
              "for them, no default: a rose-bench predictor (sgbm, raft-stereo:FILE, rose:FILE, "
              "dir:DIR, ...) that estimates it from the clear pair, once per sample, cached in "
              "OUT/.depth, so no label reaches the images (what the self-supervised training "
              "steps take), or gt, the sample's ground truth (test renditions; rose-train refuses "
              "them unless its recipe says rendition_depth: any)"),
          core::repeated_option("depth_params", &Request::depth_params,
                                "A parameter of the --depth predictor: key=value (repeatable)")
              .named_on_command_line("depth-param"),
          core::text_option("split", &Request::split, "Only samples of this split"),
          core::text_option("dataset", &Request::dataset, "Only samples of this dataset"),
          core::list_option("sequences", &Request::sequences,
                            "Only samples of these sequences (comma-separated); with --dataset, a "
                            "name of one of its manifest's sequence_lists (e.g. good_visibility) "
                            "stands for its sequences, so the renditions are those a recipe "
                            "selecting it trains on"),
          core::text_option("source_weather", &Request::source_weather,
                            "Translate the samples with this weather label (e.g. DrivingStereo's "
                            "sunny)"),
          core::quiet_option(&Request::quiet).not_recorded(),
      });
  return table;
}

}  // namespace rose::translate
