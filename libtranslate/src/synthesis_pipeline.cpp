#include "rose/translate/synthesis_pipeline.h"

#include <cmath>
#include <iostream>

#include "rose/data/atomic_file.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/error.h"
#include "rose/data/hashing.h"
#include "rose/data/image_io.h"
#include "rose/data/procedural_noise.h"
#include "rose/data/progress.h"
#include "rose/data/recording_pipeline.h"
#include "rose/translate/rendition_store.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/stereo_consistency.h"

namespace rose::translate {
namespace fs = std::filesystem;

std::uint64_t rendition_seed(std::uint64_t seed, std::int64_t sample_id, const std::string& weather,
                             int severity) {
  std::uint64_t h = data::mix_seed(seed, static_cast<std::uint64_t>(sample_id));
  h = data::mix_seed(h, data::hash_bytes(weather));
  return data::mix_seed(h, static_cast<std::uint64_t>(severity));
}

std::string rendition_folder(const std::string& weather, int severity, int default_severity) {
  return severity == default_severity ? weather : weather + "_s" + std::to_string(severity);
}

namespace {

struct WeatherJob {
  WeatherSpec spec;
  std::string folder;
  std::unique_ptr<Translator> translator;
};

struct WorkItem {
  const data::CatalogSample* sample = nullptr;
  const WeatherJob* job = nullptr;
  std::uint64_t seed = 0;
};

std::string output_name(const std::string& clear_path, const std::optional<std::string>& format) {
  if (!format) return clear_path;
  return fs::path(clear_path)
      .replace_extension(*format == "jpg" ? ".jpg" : ".png")
      .generic_string();
}

RenditionRecord new_record(const WorkItem& item, const SynthesisOptions& options) {
  const WeatherJob& job = *item.job;
  RenditionRecord record;
  record.sample_id = item.sample->sample.id;
  record.weather = job.spec.weather;
  record.severity = job.spec.severity;
  record.sample_revision = item.sample->revision;
  record.translator = job.translator->id();
  record.translator_version = job.translator->version();
  record.parameters_json = job.spec.parameters_json();
  record.seed = item.seed;
  record.output_root = fs::absolute(options.output_root).lexically_normal().generic_string();
  record.run_id = options.run_id;
  return record;
}

void mark_failed(RenditionRecord& record, const std::string& problem) {
  record.status = "failed";
  record.left_path.clear();
  record.right_path.clear();
  record.problem = problem;
}

void render(const WorkItem& item, const StereoScene& scene, const ConsistencyReference& reference,
            const SynthesisOptions& options, RenditionRecord& record) {
  const data::CatalogSample& row = *item.sample;
  const WeatherJob& job = *item.job;
  if (job.translator->needs_depth() && !scene.has_depth())
    throw data::FileError(row.root / row.sample.files.left,
                          "the sample has no ground-truth disparity, which " +
                              job.translator->id() + " needs as depth");
  const TranslatedPair pair = job.translator->translate(scene, job.spec, item.seed);
  if (pair.left.size() != scene.left.size() || pair.right.size() != scene.right.size() ||
      pair.left.type() != CV_8UC3 || pair.right.type() != CV_8UC3)
    throw std::runtime_error("translator '" + job.translator->id() +
                             "' returned images of the wrong size or type");
  const ConsistencyScore score = score_consistency(reference, scene, pair);
  record.left_path = job.folder + "/" + output_name(row.sample.files.left, options.format);
  record.right_path = job.folder + "/" + output_name(row.sample.files.right, options.format);
  const fs::path left = options.output_root / record.left_path;
  const fs::path right = options.output_root / record.right_path;
  data::write_image(left, pair.left);
  data::write_image(right, pair.right);
  record.left_hash = data::hash_to_hex(data::hash_file(left));
  record.right_hash = data::hash_to_hex(data::hash_file(right));
  if (score.pixels > 0) record.consistency = score.score;
  record.left_change = score.left_change;
  record.status = options.max_inconsistency && record.consistency &&
                          *record.consistency > *options.max_inconsistency
                      ? "rejected"
                      : "done";
}

// All pending renditions of one sample: the pair is loaded, densified and given its consistency
// reference once, whatever the number of weathers.
std::vector<RenditionRecord> process(
    const std::vector<WorkItem>& items, const SynthesisOptions& options,
    const std::map<std::string, std::unique_ptr<data::DatasetAdapter>>& adapters) {
  std::vector<RenditionRecord> records;
  for (const WorkItem& item : items) records.push_back(new_record(item, options));
  const data::CatalogSample& row = *items.front().sample;
  StereoScene scene;
  ConsistencyReference reference;
  try {
    const data::StereoFrame frame = adapters.at(row.sample.dataset)->load(row.root, row.sample);
    scene = make_stereo_scene(frame);
    reference = make_consistency_reference(scene, frame.disparity);
  } catch (const std::exception& error) {
    for (RenditionRecord& record : records) mark_failed(record, error.what());
    return records;
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    try {
      render(items[i], scene, reference, options, records[i]);
    } catch (const std::exception& error) {
      mark_failed(records[i], error.what());
    }
  }
  return records;
}

bool in_shard(const WorkItem& item, const SynthesisOptions& options) {
  if (options.shard_count <= 1) return true;
  const std::uint64_t h = rendition_seed(0x5AD5, item.sample->sample.id, item.job->spec.weather,
                                         item.job->spec.severity);
  return static_cast<int>(h % static_cast<std::uint64_t>(options.shard_count)) ==
         options.shard_index;
}

}  // namespace

SynthesisReport run_synthesis(data::Catalog& catalog, const SynthesisOptions& options) {
  if (options.weathers.empty()) throw data::UsageError("no weather to synthesise");
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count)
    throw data::UsageError("--shard must be i/N with 0 <= i < N");
  if (options.format && *options.format != "png" && *options.format != "jpg")
    throw data::UsageError("--format must be png or jpg");

  std::vector<WeatherJob> jobs;
  for (const std::string& weather : options.weathers) {
    const WeatherPreset preset = load_weather_preset(options.preset_folder / (weather + ".yaml"));
    WeatherJob job;
    job.spec = resolve_weather(preset, options.severity, options.overrides);
    job.folder = rendition_folder(weather, job.spec.severity, preset.default_severity);
    job.translator = options.make_translator ? options.make_translator(weather)
                                             : make_physics_translator(weather);
    jobs.push_back(std::move(job));
  }

  const std::vector<data::CatalogSample> samples = catalog.samples(options.filter);
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;
  for (const auto& row : samples)
    if (!adapters.count(row.sample.dataset))
      adapters[row.sample.dataset] = data::make_dataset_adapter(row.sample.dataset);

  RenditionStore store(catalog);
  const auto recorded = store.recorded();
  SynthesisReport report;
  std::vector<std::vector<WorkItem>> work;  // pending renditions, grouped by sample
  std::size_t pending = 0;
  for (const auto& row : samples) {
    std::vector<WorkItem> items;
    for (const WeatherJob& job : jobs) {
      WorkItem item{
          &row, &job,
          rendition_seed(options.seed, row.sample.id, job.spec.weather, job.spec.severity)};
      if (!in_shard(item, options)) continue;
      const auto known = recorded.find({row.sample.id, job.spec.weather, job.spec.severity});
      const bool finished = known != recorded.end() && known->second.first != "failed" &&
                            known->second.second == row.revision;
      if (finished && !options.force) {
        ++report.already_done;
        continue;
      }
      items.push_back(item);
    }
    pending += items.size();
    if (!items.empty()) work.push_back(std::move(items));
  }
  report.items = pending;
  // Leftovers of a killed run: temporary files never renamed into place.
  data::remove_stale_temporaries(options.output_root);
  if (work.empty()) return report;

  data::Progress progress("synthesise", pending, options.progress ? *options.progress : std::cerr,
                          options.progress == nullptr);
  std::vector<std::vector<RenditionRecord>> outcomes(work.size());
  data::run_recording_pipeline(
      catalog, work.size(), data::PipelineOptions{options.jobs, options.commit_every},
      [&](std::size_t index) { outcomes[index] = process(work[index], options, adapters); },
      [&](std::size_t index) {
        const data::CatalogSample& row = *work[index].front().sample;
        for (const RenditionRecord& record : outcomes[index]) {
          store.record(record);
          if (record.status == "done") ++report.done;
          if (record.status == "rejected") ++report.rejected;
          if (record.status == "failed") {
            ++report.failed;
            const std::string path = (row.root / row.sample.files.left).string();
            report.failures.push_back({record.sample_id, record.weather, path, record.problem});
            if (options.run_id) catalog.record_problem(options.run_id, path, record.problem);
          }
          progress.advance();
        }
        const std::size_t written = outcomes[index].size();
        outcomes[index] = {};
        return written;
      });
  progress.finish();
  return report;
}

}  // namespace rose::translate
