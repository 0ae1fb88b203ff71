#pragma once

// rose-synth run: every clear sample of a catalog x every requested weather -> a rendition.
//
// A oneTBB parallel_pipeline: pick the next sample with pending work (serial) -> load it once,
// then translate, score, write the two images atomically and hash them for each of its pending
// weathers (parallel) -> record in the catalog (serial: the single writer, transactions of
// short transactions of `commit_every` records). Memory is bounded by the samples in flight
// (2 x jobs). Each item's seed derives from (seed, sample identity, weather, severity), never from
// scheduling or row ids, so any --jobs, shard layout or catalog gives identical bytes, and a
// killed run restarted with the same command redoes only what was not recorded. A recorded
// rendition counts as done only while its recipe (rendition_recipe_hash) and the sample's files
// are unchanged; anything else is redone. The recipe holds the depth source when it is not the
// ground truth: another --depth redoes the renditions that need depth.
//
// A translator that needs a later instant (a right camera triggered late) needs samples that can
// be rendered again at any instant (the built-in sample, data::street_scene_source): a run that
// selects any other sample for it is refused before it starts (UsageError).
//
// Layout: DIR/<weather folder>/<dataset folder>/<relative path of the clear file>, where the
// weather folder is data::RenditionName's (data/rendition_name.h) and the dataset folder is
// catalog::dataset_folder(): two dataset roots never share an output file. Outputs never go into an
// indexed dataset (catalog::ProtectedRoots).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/data/dataset_adapter.h"
#include "rose/translate/depth_source.h"
#include "rose/translate/translator.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {

struct SynthesisOptions {
  std::filesystem::path output_root;
  std::vector<std::string> weathers;        // e.g. {"night", "fog", "rain"}
  int severity = 0;                         // 0 = each preset's default
  std::map<std::string, double> overrides;  // applied to every weather
  // Where the presets are looked up (find_weather_preset): preset_folders(manifests).
  std::vector<std::filesystem::path> preset_folders;
  std::uint64_t seed = 0;
  int jobs = 0;         // 0 = all cores
  bool force = false;   // redo finished items
  int shard_index = 0;  // --shard i/N
  int shard_count = 1;
  std::optional<std::string> format;        // "png" or "jpg"; default: the input's
  std::optional<double> max_inconsistency;  // reject renditions scoring above
  catalog::SampleFilter filter{std::nullopt, std::nullopt, std::string("clear"), {}};
  std::size_t commit_every = 16;
  std::ostream* progress = nullptr;
  std::int64_t run_id = 0;
  // Makes the translator of a weather; default: the physics translators.
  std::function<std::unique_ptr<Translator>(const std::string& weather)> make_translator;
  // Set for a translator without severity presets (a TorchScript network): its renditions have
  // severity 0, no preset parameters, and go to DIR/<weather>_<translator_name>/.
  std::optional<std::string> translator_name;
  std::size_t batch = 1;  // pairs per translate_batch() call
  // Depth for the translators that need it (depth_source.h): the ground truth, or an estimate
  // cached at DIR/.depth/<source>/<dataset folder>/<left image path>.<fingerprint>.pfm.
  DepthSource depth;
};

struct SynthesisFailure {
  std::int64_t sample_id = 0;
  std::string weather;
  std::string path;  // the clear left image, absolute
  std::string problem;
};

struct SynthesisReport {
  std::size_t items = 0;         // pending items this run worked on
  std::size_t already_done = 0;  // skipped because recorded (and --force not given)
  // Recorded as done, but a file of theirs is gone or of another size than written: made again.
  std::size_t missing_files = 0;
  std::size_t done = 0;
  std::size_t rejected = 0;
  std::size_t failed = 0;
  // Pairs left out of a job that renders a later instant (rig-delay): not the built-in sample.
  std::size_t without_later_instant = 0;
  std::vector<SynthesisFailure> failures;
};

// The item seed: a hash of (global seed, data::sample_identity, weather, severity).
std::uint64_t rendition_seed(std::uint64_t seed, const data::StereoSample& sample,
                             const std::string& weather, int severity);

// A hash of everything besides the source files that determines a rendition's bytes and status:
// the translator's id and version, the resolved parameters, the item seed, the output root (as
// catalog::resolved_path gives it) and the item's folder below it, the output format, the rejection
// threshold and, for a translator that needs depth from an estimate, the depth source.
std::string rendition_recipe_hash(const Translator& translator, const WeatherSpec& spec,
                                  std::uint64_t seed, const std::filesystem::path& output_root,
                                  const std::string& folder,
                                  const std::optional<std::string>& format,
                                  const std::optional<double>& max_inconsistency,
                                  const DepthSource& depth = {});

SynthesisReport run_synthesis(catalog::Catalog& catalog, const SynthesisOptions& options);

}  // namespace rose::translate
