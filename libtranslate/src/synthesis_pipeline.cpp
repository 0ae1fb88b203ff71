#include "rose/translate/synthesis_pipeline.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "rose/catalog/indexed_sample.h"
#include "rose/catalog/path_safety.h"
#include "rose/catalog/recording_pipeline.h"
#include "rose/catalog/rendition_store.h"
#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/procedural_noise.h"
#include "rose/core/progress.h"
#include "rose/core/shard.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/data/rendition_name.h"
#include "rose/data/street_scene.h"
#include "rose/translate/depth_cache.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/stereo_consistency.h"

namespace rose::translate {
namespace fs = std::filesystem;

std::uint64_t rendition_seed(std::uint64_t seed, const data::StereoSample& sample,
                             const std::string& weather, int severity) {
  std::uint64_t h = core::mix_seed(seed, data::sample_identity(sample));
  h = core::mix_seed(h, core::hash_bytes(weather));
  return core::mix_seed(h, static_cast<std::uint64_t>(severity));
}

std::string rendition_recipe_hash(const Translator& translator, const WeatherSpec& spec,
                                  std::uint64_t seed, const fs::path& output_root,
                                  const std::string& folder,
                                  const std::optional<std::string>& format,
                                  const std::optional<double>& max_inconsistency,
                                  const DepthSource& depth) {
  nlohmann::json recipe = {
      {"translator", translator.id()},
      {"version", translator.version()},
      {"parameters", spec.parameters_json()},
      {"seed", seed},
      {"output", output_root.generic_string() + "/" + folder},
      {"format", format.value_or("")},
      {"max_inconsistency",
       max_inconsistency ? nlohmann::json(*max_inconsistency) : nlohmann::json()}};
  // Only an estimate is named, so that renditions made from the ground truth before depth
  // sources existed stay current.
  if (translator.needs_depth() && !depth.ground_truth())
    recipe["depth"] = {{"source", depth.name}, {"version", depth.version}};
  return core::hash_to_hex(core::hash_bytes(recipe.dump()));
}

namespace {

struct WeatherJob {
  WeatherSpec spec;
  data::RenditionName name;
  std::unique_ptr<Translator> translator;
};

struct WorkItem {
  const catalog::CatalogSample* sample = nullptr;
  const WeatherJob* job = nullptr;
  std::uint64_t seed = 0;
  std::string recipe;  // rendition_recipe_hash of this item
  // For a job that renders a later instant: how to render the sample again (its marker, read once).
  const data::StreetSceneSource* later = nullptr;
};

// The folder below the output root of one sample's renditions of one weather: the weather's
// folder, then one folder per dataset root, so that two roots of the same layout never share a
// file.
std::string item_folder(const WorkItem& item) {
  return item.job->name.folder + "/" +
         catalog::dataset_folder(item.sample->sample.dataset, item.sample->root);
}

std::string output_name(const std::string& clear_path, const std::optional<std::string>& format) {
  if (!format) return clear_path;
  return fs::path(clear_path)
      .replace_extension(*format == "jpg" ? ".jpg" : ".png")
      .generic_string();
}

catalog::RenditionRecord new_record(const WorkItem& item, const SynthesisOptions& options) {
  const WeatherJob& job = *item.job;
  catalog::RenditionRecord record;
  record.sample_id = item.sample->sample.id;
  record.weather = job.spec.weather;
  record.severity = job.spec.severity;
  record.sample_revision = item.sample->revision;
  record.translator = job.translator->id();
  record.translator_version = job.translator->version();
  record.parameters_json = job.spec.parameters_json();
  record.seed = item.seed;
  record.output_root = fs::absolute(options.output_root).lexically_normal().generic_string();
  record.folder = job.name.folder;
  record.split_label = job.name.split_label;
  record.sample_fingerprint = item.sample->fingerprint;
  record.recipe_hash = item.recipe;
  record.run_id = options.run_id;
  record.depth_source = job.translator->needs_depth() ? options.depth.name : "";
  return record;
}

void mark_failed(catalog::RenditionRecord& record, const std::string& problem) {
  record.status = catalog::RenditionStatus::kFailed;
  record.left_path.clear();
  record.right_path.clear();
  record.problem = problem;
}

void require_depth(const WorkItem& item, const StereoScene& scene) {
  const catalog::CatalogSample& row = *item.sample;
  if (item.job->translator->needs_depth() && !scene.has_depth())
    throw core::FileError(row.root / row.sample.files.left,
                          "the sample has no ground-truth disparity, which " +
                              item.job->translator->id() +
                              " needs as depth (--depth sgbm, or another predictor, estimates it "
                              "from the clear pair)");
}

// Scores a translated pair, writes it atomically and fills in its record.
void finish(const WorkItem& item, const StereoScene& scene, const ConsistencyReference& reference,
            const TranslatedPair& pair, const SynthesisOptions& options,
            const catalog::ProtectedRoots& inputs, catalog::RenditionRecord& record) {
  const catalog::CatalogSample& row = *item.sample;
  const WeatherJob& job = *item.job;
  if (pair.left.size() != scene.left.size() || pair.right.size() != scene.right.size() ||
      pair.left.type() != CV_8UC3 || pair.right.type() != CV_8UC3)
    throw std::runtime_error("translator '" + job.translator->id() +
                             "' returned images of the wrong size or type");
  const ConsistencyScore score = score_consistency(reference, scene, pair);
  const std::string folder = item_folder(item);
  record.left_path = folder + "/" + output_name(row.sample.files.left, options.format);
  record.right_path = folder + "/" + output_name(row.sample.files.right, options.format);
  const fs::path left = options.output_root / record.left_path;
  const fs::path right = options.output_root / record.right_path;
  inputs.check_writable(left);
  inputs.check_writable(right);
  std::vector<fs::path> written;
  try {
    data::write_image(left, pair.left);
    written.push_back(left);
    data::write_image(right, pair.right);
    written.push_back(right);
    record.left_hash = core::hash_to_hex(core::hash_file(left));
    record.right_hash = core::hash_to_hex(core::hash_file(right));
    record.left_bytes = static_cast<std::int64_t>(fs::file_size(left));
    record.right_bytes = static_cast<std::int64_t>(fs::file_size(right));
  } catch (...) {
    // A failed rendition leaves no file of its own: not half a pair.
    std::error_code ec;
    for (const fs::path& file : written) fs::remove(file, ec);
    throw;
  }
  // A pair moved off its labels on purpose keeps no consistency to score (translator.h); how far
  // off it is, the pair's mismatch, is still worth recording.
  if (job.translator->keeps_stereo_geometry()) {
    if (std::isfinite(score.score)) record.consistency = score.score;
    if (std::isfinite(score.view_score)) record.view_consistency = score.view_score;
  }
  if (std::isfinite(score.pair_score)) record.pair_consistency = score.pair_score;
  record.left_change = score.left_change;
  record.status = options.max_inconsistency && record.consistency &&
                          *record.consistency > *options.max_inconsistency
                      ? catalog::RenditionStatus::kRejected
                      : catalog::RenditionStatus::kDone;
}

// The depth estimate of a sample's clear pair, read from its cache file when an earlier run made
// it from the same files with the same predictor, else estimated and cached.
cv::Mat1f estimated_disparity(const catalog::CatalogSample& row, const data::StereoFrame& clear,
                              const SynthesisOptions& options,
                              const catalog::ProtectedRoots& inputs) {
  const std::string source =
      core::hash_to_hex(core::hash_bytes(options.depth.name + '\0' + options.depth.version));
  const fs::path cache =
      options.output_root / ".depth" / source /
      catalog::dataset_folder(row.sample.dataset, row.root) /
      (row.sample.files.left + "." + core::hash_to_hex(row.fingerprint) + ".pfm");
  if (std::optional<cv::Mat1f> cached = read_depth_cache(cache, clear.left.size())) return *cached;
  cv::Mat1f estimate = options.depth.estimate(clear, row.sample.files.left);
  if (estimate.size() != clear.left.size())
    throw std::runtime_error("the depth predictor " + options.depth.name + " returned a " +
                             std::to_string(estimate.cols) + "x" + std::to_string(estimate.rows) +
                             " map for a " + std::to_string(clear.left.cols) + "x" +
                             std::to_string(clear.left.rows) + " pair");
  inputs.check_writable(cache);
  write_depth_cache(cache, estimate);
  return estimate;
}

// Refuses a run before it starts when `job` needs a later instant and no selected sample can be
// rendered again (a copy of the clear right view would be a fake of a late trigger). Samples
// that cannot are left out of that job alone, and counted.
void require_later_instants(
    const WeatherJob& job, const std::vector<catalog::CatalogSample>& samples,
    const std::map<const catalog::CatalogSample*, data::StreetSceneSource>& renderable) {
  if (!renderable.empty()) return;
  const catalog::CatalogSample* first = samples.empty() ? nullptr : &samples.front();
  throw core::UsageError(
      "--weather " + job.spec.weather +
      " renders the right view again at a later instant, which only the built-in sample "
      "(rose-synth sample) can" +
      (first ? "; dataset " + first->sample.dataset + " at " + first->root.string() + " cannot (" +
                   first->sample.files.left + "), nor can any other selected pair"
             : std::string("; no pair is selected")) +
      ": index the sample's pairs (rose-synth sample, rose-synth index) and select them");
}

// The right view of a built-in sample's pair at a later instant, rendered on demand.
std::function<cv::Mat(double)> later_right_view(const data::StreetSceneSource& source) {
  return [source](double seconds) {
    return data::render_street_scene_right_view(source.options, source.frame_index, seconds);
  };
}

struct LoadedSample {
  StereoScene scene;
  ConsistencyReference reference;
  std::string problem;  // why it could not be loaded
};

// All pending renditions of a few samples (one, or --batch of them): each pair is loaded,
// densified and given its consistency reference once, whatever the number of weathers; then each
// weather translates its pairs in one translate_batch() call.
std::vector<catalog::RenditionRecord> process(
    const std::vector<WorkItem>& items, const SynthesisOptions& options,
    const std::map<std::string, std::unique_ptr<data::DatasetAdapter>>& adapters,
    const catalog::ProtectedRoots& inputs) {
  std::vector<catalog::RenditionRecord> records;
  for (const WorkItem& item : items) records.push_back(new_record(item, options));
  std::map<const catalog::CatalogSample*, LoadedSample> loaded;
  for (const WorkItem& item : items) {
    if (loaded.count(item.sample)) continue;
    LoadedSample& sample = loaded[item.sample];
    const catalog::CatalogSample& row = *item.sample;
    try {
      // The scene needs the views' disparities; the noc and object maps stay unread.
      data::StereoFrame frame = catalog::load_indexed_sample(*adapters.at(row.sample.dataset), row,
                                                             catalog::TruthMaps::kDisparity);
      const bool estimated =
          !options.depth.ground_truth() &&
          std::any_of(items.begin(), items.end(), [&](const WorkItem& other) {
            return other.sample == item.sample && other.job->translator->needs_depth();
          });
      if (estimated) {
        // The scene's geometry is the estimate's alone: no ground truth reaches the images.
        frame.disparity = estimated_disparity(row, frame, options, inputs);
        frame.disparity_right.release();
      }
      sample.scene = make_stereo_scene(frame);
      for (const WorkItem& other : items)
        if (other.sample == item.sample && other.later)
          sample.scene.right_view_later = later_right_view(*other.later);
      sample.reference = make_consistency_reference(sample.scene, frame.disparity);
    } catch (const std::exception& error) {
      sample.problem = error.what();
    }
  }
  std::map<const WeatherJob*, std::vector<std::size_t>> by_job;  // items that can be translated
  for (std::size_t i = 0; i < items.size(); ++i) {
    const LoadedSample& sample = loaded.at(items[i].sample);
    try {
      if (!sample.problem.empty()) throw std::runtime_error(sample.problem);
      require_depth(items[i], sample.scene);
      by_job[items[i].job].push_back(i);
    } catch (const std::exception& error) {
      mark_failed(records[i], error.what());
    }
  }
  for (const auto& [job, indices] : by_job) {
    std::vector<const StereoScene*> scenes;
    std::vector<std::uint64_t> seeds;
    for (const std::size_t i : indices) {
      scenes.push_back(&loaded.at(items[i].sample).scene);
      seeds.push_back(items[i].seed);
    }
    std::vector<TranslatedPair> pairs;
    try {
      pairs = job->translator->translate_batch(scenes, job->spec, seeds);
      if (pairs.size() != indices.size())
        throw std::runtime_error("translator '" + job->translator->id() +
                                 "' returned the wrong number of pairs");
    } catch (const std::exception& error) {
      for (const std::size_t i : indices) mark_failed(records[i], error.what());
      continue;
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const std::size_t i = indices[k];
      const LoadedSample& sample = loaded.at(items[i].sample);
      try {
        finish(items[i], sample.scene, sample.reference, pairs[k], options, inputs, records[i]);
      } catch (const std::exception& error) {
        mark_failed(records[i], error.what());
      }
    }
  }
  return records;
}

std::size_t batch_samples(const std::vector<WorkItem>& unit) {
  std::set<const catalog::CatalogSample*> samples;
  for (const WorkItem& item : unit) samples.insert(item.sample);
  return samples.size();
}

// Shard membership from the sample's identity, so that catalogs indexed separately split the
// same work the same way.
bool in_shard(const WorkItem& item, const SynthesisOptions& options) {
  const core::Shard shard{options.shard_index, options.shard_count};
  return shard.takes(
      rendition_seed(0x5AD5, item.sample->sample, item.job->spec.weather, item.job->spec.severity));
}

}  // namespace

SynthesisReport run_synthesis(catalog::Catalog& catalog, const SynthesisOptions& options) {
  if (options.weathers.empty()) throw core::UsageError("no weather to synthesise");
  core::Shard{options.shard_index, options.shard_count}.require_valid();
  if (options.format && *options.format != "png" && *options.format != "jpg")
    throw core::UsageError("--format must be png or jpg");

  if (options.batch < 1) throw core::UsageError("--batch must be at least 1");
  if (options.jobs < 0) throw core::UsageError("--jobs must be 0 (all cores) or more");
  const std::set<std::string> distinct(options.weathers.begin(), options.weathers.end());
  if (distinct.size() != options.weathers.size())
    throw core::UsageError("a weather is listed twice in --weather");
  for (const std::string& weather : options.weathers)
    catalog::require_path_component(weather, "--weather");
  if (options.translator_name) {
    catalog::require_path_component(*options.translator_name, "the translator's name");
    if (!options.overrides.empty())
      throw core::UsageError(
          "--set and --params are for physics translators; a network "
          "translator has no parameters to override");
    if (options.severity != 0)
      throw core::UsageError(
          "--severity is for physics translators; a network translator has "
          "no severities");
  }

  std::vector<WeatherJob> jobs;
  std::vector<WeatherPreset> presets;
  if (!options.translator_name)
    for (const std::string& weather : options.weathers)
      presets.push_back(load_weather_preset(find_weather_preset(options.preset_folders, weather)));
  if (!presets.empty()) require_known_overrides(presets, options.overrides);
  for (std::size_t w = 0; w < options.weathers.size(); ++w) {
    const std::string& weather = options.weathers[w];
    WeatherJob job;
    if (options.translator_name) {
      job.spec.weather = weather;
      job.spec.severity = 0;
      job.name = data::network_rendition_name(weather, *options.translator_name);
    } else {
      job.spec = resolve_weather(presets[w], options.severity, options.overrides);
      job.name =
          data::preset_rendition_name(weather, job.spec.severity, presets[w].default_severity);
    }
    job.translator = options.make_translator ? options.make_translator(weather)
                                             : make_physics_translator(weather);
    jobs.push_back(std::move(job));
  }

  // Outputs go beside the indexed datasets, never into one (nor through a link into one).
  const catalog::ProtectedRoots inputs = catalog::ProtectedRoots::of_catalog(catalog);
  inputs.check_outside(options.output_root, "--out");
  for (const WeatherJob& job : jobs)
    inputs.check_disjoint(options.output_root / job.name.folder, "the output folder");

  const std::vector<catalog::CatalogSample> samples = catalog.samples(options.filter);
  const bool any_later_instant = std::any_of(jobs.begin(), jobs.end(), [](const WeatherJob& job) {
    return job.translator->needs_later_instant();
  });
  // The samples that can render a later instant (the built-in one's marker), each read once.
  std::map<const catalog::CatalogSample*, data::StreetSceneSource> renderable;
  if (any_later_instant)
    for (const catalog::CatalogSample& row : samples)
      if (auto source = data::street_scene_source(row.root, row.sample))
        renderable.emplace(&row, std::move(*source));
  for (const WeatherJob& job : jobs)
    if (job.translator->needs_later_instant()) require_later_instants(job, samples, renderable);
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;
  for (const auto& row : samples)
    if (!adapters.count(row.sample.dataset))
      adapters[row.sample.dataset] = data::make_dataset_adapter(row.sample.dataset);

  catalog::RenditionStore store(catalog);
  const auto recorded = store.recorded();
  const fs::path resolved_output = catalog::resolved_path(options.output_root);
  SynthesisReport report;
  std::vector<std::vector<WorkItem>> work;  // pending renditions, grouped by sample
  std::size_t pending = 0;
  for (const auto& row : samples) {
    std::vector<WorkItem> items;
    const auto later = renderable.find(&row);
    for (const WeatherJob& job : jobs) {
      WorkItem item{&row,
                    &job,
                    rendition_seed(options.seed, row.sample, job.spec.weather, job.spec.severity),
                    {}};
      if (!in_shard(item, options)) continue;
      if (job.translator->needs_later_instant()) {
        if (later == renderable.end()) {
          ++report.without_later_instant;
          continue;
        }
        item.later = &later->second;
      }
      item.recipe = rendition_recipe_hash(*job.translator, job.spec, item.seed, resolved_output,
                                          item_folder(item), options.format,
                                          options.max_inconsistency, options.depth);
      const auto known = recorded.find({row.sample.id, job.name.folder});
      const bool finished =
          known != recorded.end() && catalog::is_current(known->second, row, item.recipe);
      if (finished && !options.force) {
        ++report.already_done;
        continue;
      }
      if (!finished && known != recorded.end() &&
          catalog::made_as_now(known->second, row, item.recipe))
        ++report.missing_files;  // made as now, but a file of it is gone
      items.push_back(item);
    }
    pending += items.size();
    if (items.empty()) continue;
    // --batch K: K consecutive samples form one unit of work.
    if (!work.empty() && batch_samples(work.back()) < options.batch)
      work.back().insert(work.back().end(), items.begin(), items.end());
    else
      work.push_back(std::move(items));
  }
  report.items = pending;
  // Leftovers of a killed run: temporary files never renamed into place, in this run's folders
  // only (--out may hold other things, even a dataset).
  for (const WeatherJob& job : jobs)
    core::remove_stale_temporaries(options.output_root / job.name.folder);
  if (work.empty()) return report;

  core::Progress progress("synthesise", pending, options.progress ? *options.progress : std::cerr,
                          options.progress == nullptr);
  std::vector<std::vector<catalog::RenditionRecord>> outcomes(work.size());
  catalog::run_recording_pipeline(
      catalog, work.size(), catalog::PipelineOptions{options.jobs, options.commit_every},
      [&](std::size_t index) { outcomes[index] = process(work[index], options, adapters, inputs); },
      [&](std::size_t index) {
        for (std::size_t k = 0; k < outcomes[index].size(); ++k) {
          const catalog::RenditionRecord& record = outcomes[index][k];
          const catalog::CatalogSample& row = *work[index][k].sample;  // records follow the items
          store.record(record);
          if (record.status == catalog::RenditionStatus::kDone) ++report.done;
          if (record.status == catalog::RenditionStatus::kRejected) ++report.rejected;
          if (record.status == catalog::RenditionStatus::kFailed) {
            ++report.failed;
            const std::string path = (row.root / row.sample.files.left).string();
            report.failures.push_back({record.sample_id, record.weather, path, record.problem});
            if (options.run_id) catalog.record_problem(options.run_id, path, record.problem);
          }
          progress.advance();
        }
        outcomes[index] = {};
      });
  progress.finish();
  return report;
}

}  // namespace rose::translate
