#include "rose/eval/benchmark_merge.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "recorded_options.h"
#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/rendition_store.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"

namespace rose::eval {

using catalog::BenchmarkItem;
using catalog::BenchmarkItemKey;
using catalog::BenchmarkRecord;
using catalog::BenchmarkStore;
using catalog::Catalog;
using catalog::CatalogSample;
using catalog::ErrorCounts;
using catalog::ItemStatus;
using catalog::kErrorThresholds;
using catalog::kRegionCount;
using catalog::PanelRank;
using catalog::Region;
using catalog::region_name;
using catalog::RenditionKey;
using catalog::RenditionRecord;
using catalog::RenditionStore;
using catalog::SampleScore;
using catalog::Scope;
using catalog::scope_name;
using catalog::StoredPanel;

namespace {

// A sample as every catalog names it: dataset adapter, root, left image path.
using SampleName = std::tuple<std::string, std::string, std::string>;

SampleName sample_name(const CatalogSample& row) {
  return {row.sample.dataset, row.root.string(), row.sample.files.left};
}

// A rendition of the catalog merged into, as a shard's item must match it: the item's input hash
// is the left image's hash it was scored on (eval's new_item), so a rendition regenerated into
// the same folder since the shard ran no longer takes the shard's scores.
struct TargetRendition {
  std::int64_t id = 0;
  std::string left_hash;
};

// What a merge needs of the catalog it merges into: its samples and renditions by the names every
// catalog gives them, and where each rendition comes in the order a run scores pairs in.
struct MergeTarget {
  std::vector<CatalogSample> rows;
  std::map<SampleName, const CatalogSample*> samples;
  std::map<RenditionKey, TargetRendition> renditions;
  std::map<std::int64_t, std::size_t> rendition_position;  // in RenditionStore::all()
};

MergeTarget read_merge_target(Catalog& catalog) {
  MergeTarget target;
  target.rows = catalog.samples();
  for (const CatalogSample& row : target.rows) target.samples[sample_name(row)] = &row;
  const std::vector<RenditionRecord> renditions = RenditionStore(catalog).all();
  for (std::size_t i = 0; i < renditions.size(); ++i) {
    target.renditions[{renditions[i].sample_id, renditions[i].folder}] = {renditions[i].id,
                                                                          renditions[i].left_hash};
    target.rendition_position[renditions[i].id] = i;
  }
  return target;
}

// Where a pair comes in the order a single run scores pairs in, and with one worker records them
// in (eval::collect_benchmark_inputs): samples by id, each sample's own pair first, then its
// renditions as RenditionStore::all lists them. Of two kept predictions with the same EPE a run
// keeps the one it recorded first.
std::pair<std::int64_t, std::size_t> scoring_position(const MergeTarget& target,
                                                      const BenchmarkItemKey& key) {
  if (key.second == 0) return {key.first, 0};
  const auto found = target.rendition_position.find(key.second);
  return {key.first, found == target.rendition_position.end() ? SIZE_MAX : 1 + found->second};
}

// A shard's benchmark in the target's ids: its items (without ids), and its kept predictions
// whose sample and rendition ids say which item they show.
struct ShardBenchmark {
  BenchmarkRecord record;
  std::vector<BenchmarkItem> items;
  std::vector<StoredPanel> panels;
};

struct ShardContents {
  std::filesystem::path path;
  std::vector<ShardBenchmark> benchmarks;  // those it ran as a shard
  // The others: a shard's copy holds every benchmark of the catalog it was copied from, as it was
  // then, and folding those back would undo what the catalog did with them since (a --force
  // rerun's cleared items).
  std::vector<std::string> not_sharded;
  std::size_t unmatched = 0;
};

// What no scoring can produce in `score`, empty when nothing: a count below 0 or above the pixels
// it is counted among (over a threshold or D1 above the valid pixels, more pixels over a threshold
// than over a lower one, D1 outliers that are not over 3 px, predicted or valid pixels of "all"
// above the ground truth's), a sum of errors that is negative or not finite. A catalog's counts
// are data anyone may have edited: a merge refuses a shard holding such counts rather than
// report an EPE of -3.5e61.
std::string impossible_counts(const SampleScore& score) {
  const auto number = [](double value) {
    std::ostringstream text;
    text << value;  // "0.5", "3", "-1e+300"
    return text.str();
  };
  if (score.ground_truth_pixels < 0 || score.predicted_pixels < 0 ||
      score.predicted_pixels > score.ground_truth_pixels)
    return std::to_string(score.predicted_pixels) + " predicted of " +
           std::to_string(score.ground_truth_pixels) + " ground-truth pixels";
  constexpr std::size_t kThreePixels = 3;  // kErrorThresholds[3] = 3.0, D1's absolute threshold
  for (const Scope scope : {Scope::kFilled, Scope::kEst})
    for (int r = 0; r < kRegionCount; ++r) {
      const std::optional<ErrorCounts>& counts = score.at(scope, static_cast<Region>(r));
      if (!counts) continue;
      const std::string where =
          std::string(" (") + scope_name(scope) + " " + region_name(static_cast<Region>(r)) + ")";
      if (counts->valid < 0 ||
          (static_cast<Region>(r) == Region::kAll && counts->valid > score.ground_truth_pixels))
        return std::to_string(counts->valid) + " valid pixels of " +
               std::to_string(score.ground_truth_pixels) + " with ground truth" + where;
      if (!std::isfinite(counts->abs_error_sum) || counts->abs_error_sum < 0)
        return "a sum of errors of " + number(counts->abs_error_sum) + where;
      std::int64_t previous = counts->valid;
      for (std::size_t t = 0; t < counts->over.size(); ++t) {
        if (counts->over[t] < 0 || counts->over[t] > previous)
          return std::to_string(counts->over[t]) + " pixels over " + number(kErrorThresholds[t]) +
                 " px of " + std::to_string(previous) +
                 (t == 0 ? " valid" : " over the lower threshold") + where;
        previous = counts->over[t];
      }
      if (counts->d1 < 0 || counts->d1 > counts->over[kThreePixels])
        return std::to_string(counts->d1) + " D1 outliers of " +
               std::to_string(counts->over[kThreePixels]) + " pixels over 3 px" + where;
    }
  return "";
}

// A shard's counts are folded into the catalog's reports as they are: counts no scoring can give
// (impossible_counts) or a latency below 0 refuse the whole shard, by name.
void refuse_impossible_item(const std::filesystem::path& shard, const BenchmarkRecord& record,
                            const BenchmarkItem& item, const CatalogSample& sample) {
  std::string problem = impossible_counts(item.score);
  const std::optional<double>& latency = item.latency_ms;
  if (problem.empty() && latency && !(*latency >= 0 && std::isfinite(*latency)))
    problem = "a latency of " + std::to_string(*latency) + " ms";
  if (!problem.empty())
    throw core::FileError(shard, "benchmark '" + record.name + "': the " + item.split_label +
                                     " item of " + sample.sample.files.left + " holds " + problem +
                                     ", which no scoring gives; a damaged or edited shard is not "
                                     "merged");
}

// Opens (and so migrates) a shard and reads the benchmarks it ran as a shard, mapped onto the
// target.
ShardContents read_shard(const std::filesystem::path& path, const Catalog& into,
                         const MergeTarget& target) {
  Catalog::require_existing(path);
  std::error_code ec;
  if (std::filesystem::equivalent(path, into.path(), ec))
    throw core::UsageError("the shard " + path.string() +
                           " is the catalog it would be merged into");
  Catalog shard(path);
  ShardContents contents;
  contents.path = path;

  // An item is the target's only when scored on the files the target indexes: same name, same
  // fingerprint, and the shard's current revision of them.
  struct MappedSample {
    const CatalogSample* target = nullptr;
    std::int64_t shard_revision = 0;
  };
  std::map<std::int64_t, MappedSample> samples;
  for (const CatalogSample& row : shard.samples()) {
    const auto found = target.samples.find(sample_name(row));
    if (found != target.samples.end() && found->second->fingerprint == row.fingerprint)
      samples[row.sample.id] = {found->second, row.revision};
  }
  std::map<std::int64_t, const TargetRendition*> renditions;  // by the shard's rendition id
  for (const RenditionRecord& record : RenditionStore(shard).all()) {
    const auto sample = samples.find(record.sample_id);
    if (sample == samples.end()) continue;
    const auto found = target.renditions.find({sample->second.target->sample.id, record.folder});
    if (found != target.renditions.end()) renditions[record.id] = &found->second;
  }

  BenchmarkStore store(shard);
  for (const BenchmarkRecord& record : store.all()) {
    if (!recorded::ran_as_shard(recorded::parse(record.options_json))) {
      contents.not_sharded.push_back(record.name);
      continue;
    }
    ShardBenchmark benchmark;
    benchmark.record = record;
    std::map<std::int64_t, BenchmarkItemKey> target_keys;  // by the shard's item id
    for (auto& entry : store.items(record.id, /*with_counts=*/true)) {
      BenchmarkItem& item = entry.second;
      const auto sample = samples.find(item.sample_id);
      const auto rendition = renditions.find(item.rendition_id);
      const bool of_rendition = item.rendition_id != 0;
      if (sample == samples.end() || item.sample_revision != sample->second.shard_revision ||
          (of_rendition &&
           (rendition == renditions.end() || item.input_hash != rendition->second->left_hash))) {
        ++contents.unmatched;
        continue;
      }
      refuse_impossible_item(path, record, item, *sample->second.target);
      const BenchmarkItemKey target_key{sample->second.target->sample.id,
                                        of_rendition ? rendition->second->id : 0};
      target_keys[item.id] = target_key;
      item.id = 0;
      item.sample_id = target_key.first;
      item.rendition_id = target_key.second;
      item.sample_revision = sample->second.target->revision;
      item.run_id = 0;  // the shard's runs are not the target's
      benchmark.items.push_back(std::move(item));
    }
    for (StoredPanel& panel : store.panels(record.id, /*with_png=*/true)) {
      const auto found = target_keys.find(panel.item_id);
      if (found == target_keys.end()) continue;
      if (!std::isfinite(panel.epe) || panel.epe < 0)
        throw core::FileError(path, "benchmark '" + record.name + "': a kept prediction of the " +
                                        panel.split_label + " split has an EPE of " +
                                        std::to_string(panel.epe) +
                                        "; a damaged or edited shard is not merged");
      panel.item_id = 0;
      panel.sample_id = found->second.first;
      panel.rendition_id = found->second.second;
      benchmark.panels.push_back(std::move(panel));
    }
    contents.benchmarks.push_back(std::move(benchmark));
  }
  return contents;
}

// The first option two shards' records of one benchmark differ in, "" when none.
std::string shard_options_difference(const BenchmarkRecord& record, const BenchmarkRecord& other) {
  const nlohmann::json mine = recorded::shared_by_shards(record.options_json);
  const nlohmann::json theirs = recorded::shared_by_shards(other.options_json);
  nlohmann::json keys = mine;
  keys.update(theirs);  // every key either has
  for (const auto& entry : keys.items()) {
    const std::string& key = entry.key();
    const nlohmann::json& value = mine.contains(key) ? mine.at(key) : nlohmann::json();
    const nlohmann::json& other_value = theirs.contains(key) ? theirs.at(key) : nlohmann::json();
    if (value != other_value) return key;
  }
  return "";
}

std::string option_text(const BenchmarkRecord& record, const std::string& key) {
  const nlohmann::json options = recorded::shared_by_shards(record.options_json);
  return options.contains(key) ? options.at(key).dump() : "(none)";
}

// Shards of one benchmark must have scored with what the catalog's (or the first shard's that
// has it) was made with, or their items would not be one benchmark's; and with what the first
// shard of it selected and recorded, or they would not be shares of one run. (The catalog's own
// options may be another run's, as a resumed run's may: they are not compared.)
void check_mergeable(const Catalog& into, const std::vector<BenchmarkRecord>& existing,
                     const std::vector<ShardContents>& shards) {
  const auto refuse = [](const ShardContents& shard, const std::string& name,
                         const std::string& here, const std::string& where,
                         const std::string& there) {
    throw core::MismatchError(shard.path, "benchmark '" + name + "' was run here with " + here +
                                              ", but in " + where + " with " + there +
                                              "; merge only shards of one run (same predictor, "
                                              "weights, scoring options and selection), or rerun "
                                              "this one under another --name");
  };
  std::map<std::string, std::pair<const BenchmarkRecord*, std::string>> first;  // by name
  std::map<std::string, std::pair<const BenchmarkRecord*, std::string>> first_shard;
  for (const BenchmarkRecord& record : existing)
    first[record.name] = {&record, "the catalog " + into.path().string()};
  for (const ShardContents& shard : shards)
    for (const ShardBenchmark& benchmark : shard.benchmarks) {
      const BenchmarkRecord& record = benchmark.record;
      const std::pair here{&record, "the shard " + shard.path.string()};
      if (const auto [found, added] = first.emplace(record.name, here); !added) {
        const BenchmarkRecord& earlier = *found->second.first;
        const std::string difference = catalog::benchmark_difference(record, earlier);
        if (!difference.empty())
          refuse(shard, record.name, difference, found->second.second,
                 catalog::benchmark_difference(earlier, record));
      }
      if (const auto [found, added] = first_shard.emplace(record.name, here); !added) {
        const BenchmarkRecord& earlier = *found->second.first;
        const std::string key = shard_options_difference(record, earlier);
        if (!key.empty())
          refuse(shard, record.name, "option " + key + " " + option_text(record, key),
                 found->second.second, option_text(earlier, key));
      }
    }
}

// A kept prediction that may stay or come in: this catalog's (`shard` SIZE_MAX) or a shard's.
struct PanelCandidate {
  const StoredPanel* panel = nullptr;
  std::size_t shard = SIZE_MAX;
};

}  // namespace

BenchmarkMergeSummary merge_benchmark_shards(
    Catalog& into, const std::vector<std::filesystem::path>& shard_paths) {
  BenchmarkStore store(into);
  const MergeTarget target = read_merge_target(into);
  std::vector<ShardContents> shards;
  for (const std::filesystem::path& path : shard_paths)
    shards.push_back(read_shard(path, into, target));
  check_mergeable(into, store.all(), shards);

  BenchmarkMergeSummary summary;
  for (const ShardContents& shard : shards) summary.unmatched += shard.unmatched;
  // Each name's benchmarks, in the order the shards were given: the first one's record makes a
  // benchmark this catalog does not have yet.
  std::vector<std::string> names;
  std::map<std::string, std::vector<std::pair<std::size_t, const ShardBenchmark*>>> by_name;
  for (std::size_t s = 0; s < shards.size(); ++s)
    for (const ShardBenchmark& benchmark : shards[s].benchmarks) {
      auto& runs = by_name[benchmark.record.name];
      if (runs.empty()) names.push_back(benchmark.record.name);
      runs.emplace_back(s, &benchmark);
    }
  summary.benchmarks = names.size();
  std::set<std::string> not_sharded;
  for (const ShardContents& shard : shards)
    for (const std::string& name : shard.not_sharded)
      if (!by_name.count(name)) not_sharded.insert(name);
  summary.skipped_benchmarks = not_sharded.size();

  into.write_transaction([&] {
    for (const std::string& name : names) {
      const std::vector<std::pair<std::size_t, const ShardBenchmark*>>& runs = by_name.at(name);
      std::optional<BenchmarkRecord> existing = store.find(name);
      if (!existing) {
        BenchmarkRecord created = runs.front().second->record;
        created.run_id = 0;
        created.peak_memory_bytes.reset();
        std::vector<std::string> records;
        for (const auto& [s, benchmark] : runs) records.push_back(benchmark->record.options_json);
        created.options_json = recorded::merged(records);
        created.id = store.save(created);
        existing = created;
      }
      const std::int64_t benchmark_id = existing->id;

      std::map<BenchmarkItemKey, BenchmarkItem> merged = store.items(benchmark_id);
      std::map<BenchmarkItemKey, std::size_t> written_from;  // the shard each written item is from
      std::optional<std::int64_t> peak = existing->peak_memory_bytes;
      for (const auto& [s, benchmark] : runs) {
        if (benchmark->record.peak_memory_bytes)
          peak = std::max(peak.value_or(0), *benchmark->record.peak_memory_bytes);
        for (BenchmarkItem item : benchmark->items) {
          const BenchmarkItemKey key{item.sample_id, item.rendition_id};
          const auto found = merged.find(key);
          // A done item is never replaced by a failure and always replaces one; of two alike, the
          // later stays (what a shard's copy started with is no later than the catalog's).
          const bool replaces =
              found == merged.end() ||
              (item.status == found->second.status ? item.created_at > found->second.created_at
                                                   : item.status == ItemStatus::kDone);
          if (!replaces) {
            // Only a failure scored after the done item is news: an earlier one is what a copy
            // started with, left there because another shard had the pair.
            if (item.status == ItemStatus::kFailed && item.created_at > found->second.created_at)
              ++summary.failures_not_merged;
            continue;
          }
          item.benchmark_id = benchmark_id;
          item.id = store.record(item);
          written_from[key] = s;
          merged[key] = std::move(item);
          ++summary.items;
        }
      }
      if (peak) store.set_peak_memory(benchmark_id, *peak);

      // The kept predictions: of the candidates still showing the item as merged (this
      // catalog's where no shard replaced its item, a shard's where its item was written), the
      // best and worst by EPE per split.
      const std::vector<StoredPanel> kept = store.panels(benchmark_id, false);
      std::map<std::pair<std::string, PanelRank>, std::vector<PanelCandidate>> candidates;
      for (const StoredPanel& panel : kept) {
        std::vector<PanelCandidate>& of_place = candidates[{panel.split_label, panel.rank}];
        if (!written_from.count({panel.sample_id, panel.rendition_id}))
          of_place.push_back({&panel, SIZE_MAX});
      }
      for (const auto& [s, benchmark] : runs)
        for (const StoredPanel& panel : benchmark->panels) {
          const auto from = written_from.find({panel.sample_id, panel.rendition_id});
          if (from != written_from.end() && from->second == s)
            candidates[{panel.split_label, panel.rank}].push_back({&panel, s});
        }
      for (const auto& [place, of_place] : candidates) {
        const PanelRank rank = place.second;
        const auto beats = [&](const PanelCandidate& a, const PanelCandidate& b) {
          if (a.panel->epe != b.panel->epe)
            return rank == PanelRank::kBest ? a.panel->epe < b.panel->epe
                                            : a.panel->epe > b.panel->epe;
          return scoring_position(target, {a.panel->sample_id, a.panel->rendition_id}) <
                 scoring_position(target, {b.panel->sample_id, b.panel->rendition_id});
        };
        if (of_place.empty()) {  // its item was rescored by a shard that kept another
          store.remove_panel(benchmark_id, place.first, rank);
          continue;
        }
        const PanelCandidate winner = *std::min_element(of_place.begin(), of_place.end(), beats);
        if (winner.shard == SIZE_MAX) continue;  // what this catalog keeps already
        StoredPanel panel = *winner.panel;
        panel.item_id = merged.at({panel.sample_id, panel.rendition_id}).id;
        store.keep_panel(benchmark_id, panel);
      }
    }
  });
  return summary;
}

}  // namespace rose::eval
