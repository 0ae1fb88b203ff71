#include "rose/eval/benchmark_run.h"

#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "machine_description.h"
#include "process_memory.h"
#include "recorded_options.h"
#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/indexed_sample.h"
#include "rose/catalog/recording_pipeline.h"
#include "rose/core/error.h"
#include "rose/core/progress.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/training_exposure.h"
#include "rose/eval/kept_prediction.h"
#include "rose/eval/metrics.h"

namespace rose::eval {

namespace {

catalog::BenchmarkItem new_item(const BenchmarkInput& input, std::int64_t benchmark_id,
                                std::int64_t run_id) {
  catalog::BenchmarkItem item;
  item.benchmark_id = benchmark_id;
  item.sample_id = input.sample->sample.id;
  item.rendition_id = input.rendition_id();
  item.split_label = input.label;
  item.sample_revision = input.sample->revision;
  item.input_hash = input.rendition ? input.rendition->left_hash : "";
  item.run_id = run_id;
  return item;
}

bool is_finished(const std::map<catalog::BenchmarkItemKey, catalog::BenchmarkItem>& recorded,
                 const catalog::BenchmarkItem& item) {
  const auto found = recorded.find({item.sample_id, item.rendition_id});
  return found != recorded.end() && found->second.status == catalog::ItemStatus::kDone &&
         found->second.sample_revision == item.sample_revision &&
         found->second.input_hash == item.input_hash;
}

// What must match for a rerun under the same name to add to the same benchmark.
void check_compatible(const catalog::BenchmarkRecord& existing,
                      const catalog::BenchmarkRecord& wanted) {
  const std::string difference = catalog::benchmark_difference(existing, wanted);
  if (!difference.empty())
    throw core::UsageError("benchmark '" + existing.name + "' was made with " + difference +
                           "; use another --name, or --force to rescore it");
}

// What a run killed outright (after recording items, before writing their panels) leaves wrong,
// found from what is recorded. A kept panel whose item now has another EPE, or none, is stale:
// the item was scored again and its new panel never written; it is ignored, and its item is
// scored again. Then, per split and rank, the best (lowest EPE) or worst done item (of those in
// `share`, when given, as PanelKeeper counts) is scored again where no valid panel of the
// benchmark is kept or that item beats it. Their predictions are gone, so both are scored again.
// Comparing with the panels of the whole benchmark, not of the share, keeps a shard from
// rescoring its own best on every run where another share holds the split's panel.
struct PanelRepair {
  std::set<catalog::BenchmarkItemKey> rescore;
  std::set<std::int64_t> stale_panel_items;
};

// The EPE a panel ranks an item by (all pixels, the run's primary scope): none for an item that
// failed or scored no pixel, which holds no panel.
std::optional<double> panel_epe(const catalog::BenchmarkItem& item, Scope primary) {
  const std::optional<ErrorCounts>& counts = item.score.at(primary, Region::kAll);
  if (item.status != catalog::ItemStatus::kDone || !counts || counts->valid == 0)
    return std::nullopt;
  return metrics_of(*counts).epe;
}

// Whether an item of EPE `epe` takes the place of one of `kept` as the split's best or worst.
bool outranks(catalog::PanelRank rank, double epe, double kept) {
  return rank == catalog::PanelRank::kBest ? epe < kept : epe > kept;
}

PanelRepair panel_repair(
    const std::vector<KeptPrediction>& panels,
    const std::map<catalog::BenchmarkItemKey, catalog::BenchmarkItem>& recorded, Scope primary,
    const std::set<catalog::BenchmarkItemKey>* share) {
  const auto in_share = [share](const catalog::BenchmarkItemKey& key) {
    return !share || share->count(key) > 0;
  };
  using Key = std::pair<std::string, catalog::PanelRank>;
  PanelRepair repair;
  std::map<Key, double> kept;
  for (const KeptPrediction& panel : panels) {
    const catalog::BenchmarkItemKey item{panel.sample_id, panel.rendition_id};
    const auto found = recorded.find(item);
    const std::optional<double> epe =
        found == recorded.end() ? std::nullopt : panel_epe(found->second, primary);
    if (epe && *epe == panel.epe) {
      kept[{panel.split_label, panel.rank}] = panel.epe;
      continue;
    }
    repair.stale_panel_items.insert(panel.item_id);
    if (found != recorded.end() && in_share(item)) repair.rescore.insert(item);
  }
  std::map<Key, std::pair<catalog::BenchmarkItemKey, double>> extremes;
  for (const auto& [key, item] : recorded) {
    const std::optional<double> epe = panel_epe(item, primary);
    if (!in_share(key) || !epe) continue;
    for (const catalog::PanelRank rank : {catalog::PanelRank::kBest, catalog::PanelRank::kWorst}) {
      const auto found = extremes.find({item.split_label, rank});
      if (found == extremes.end() || outranks(rank, *epe, found->second.second))
        extremes[{item.split_label, rank}] = {key, *epe};
    }
  }
  for (const auto& [key, extreme] : extremes) {
    const auto found = kept.find(key);
    if (found == kept.end() || outranks(key.second, extreme.second, found->second))
      repair.rescore.insert(extreme.first);
  }
  return repair;
}

// The best and worst prediction of each split by EPE, across runs of the same benchmark: what is
// kept in the catalog at the start, updated as items are recorded. A new best or worst waits in
// memory until the run's last batch of items is recorded (write_pending(), in that transaction,
// also when the run stops on an error or an interrupt): each kept map is encoded once per run,
// not at every improvement (in the first batches of a run the best and worst change often), and
// once for both ranks. A run killed outright keeps no new panel; the next run scores again the
// items whose panel is missing, and starts without the panels that went stale (panel_repair()).
//
// A shard starts only from what is kept of its own share (`share`, when given): each shard then
// keeps the best and worst of its share and merge_benchmark_shards picks across shards. Starting
// from a pair of another share would hide the shard's own best behind it, and lose it for good if
// that pair's own shard rescored it worse.
class PanelKeeper {
 public:
  PanelKeeper(catalog::BenchmarkStore& store, std::int64_t benchmark_id, Scope primary,
              const std::vector<KeptPrediction>& panels,
              const std::set<catalog::BenchmarkItemKey>* share,
              const std::set<std::int64_t>& stale_panel_items)
      : store_(store), benchmark_id_(benchmark_id), primary_(primary) {
    for (const KeptPrediction& kept : panels)
      if ((!share || share->count({kept.sample_id, kept.rendition_id})) &&
          !stale_panel_items.count(kept.item_id))
        kept_[{kept.split_label, kept.rank}] = {kept.item_id, kept.epe};
  }

  void consider(std::int64_t item_id, const catalog::BenchmarkItem& item,
                const cv::Mat1f& prediction) {
    const std::optional<double> epe = panel_epe(item, primary_);
    if (!epe) {
      forget(item_id);
      return;
    }
    for (const catalog::PanelRank rank : {catalog::PanelRank::kBest, catalog::PanelRank::kWorst}) {
      const std::pair key{item.split_label, rank};
      const auto found = kept_.find(key);
      const bool better = found == kept_.end() || found->second.first == item_id ||
                          outranks(rank, *epe, found->second.second);
      if (!better) continue;
      pending_[key] = {item.split_label,  rank, item_id,   item.sample_id,
                       item.rendition_id, *epe, prediction};
      kept_[key] = {item_id, *epe};
    }
  }

  void write_pending() {
    std::map<std::int64_t, catalog::StoredPanel> encoded;  // by item: best and worst share one
    for (const auto& [key, kept] : pending_) {
      auto found = encoded.find(kept.item_id);
      if (found == encoded.end())
        found = encoded.emplace(kept.item_id, stored_panel_of(kept)).first;
      found->second.rank = kept.rank;
      store_.keep_panel(benchmark_id_, found->second);
    }
    pending_.clear();
  }

 private:
  void forget(std::int64_t item_id) {
    bool kept = false;
    for (auto it = kept_.begin(); it != kept_.end();)
      if (it->second.first == item_id) {
        pending_.erase(it->first);
        it = kept_.erase(it);
        kept = true;
      } else {
        ++it;
      }
    if (kept) store_.remove_panels_of_item(item_id);
  }

  using Key = std::pair<std::string, catalog::PanelRank>;
  catalog::BenchmarkStore& store_;
  std::int64_t benchmark_id_;
  Scope primary_;
  std::map<Key, std::pair<std::int64_t, double>> kept_;  // item and EPE, stored or pending
  std::map<Key, KeptPrediction> pending_;
};

// The pairs whose frame the predictor's weights were trained on: per label, and their samples.
struct SeenPairs {
  std::map<std::string, std::size_t> per_label;
  std::set<std::int64_t> samples;
};

SeenPairs seen_pairs(const BenchmarkInputs& selected, const data::TrainingExposure& exposure) {
  SeenPairs seen;
  if (exposure.empty()) return seen;
  std::map<std::int64_t, bool> of_sample;  // a frame's identity reads its image once
  for (const BenchmarkInput& input : selected.inputs) {
    const catalog::CatalogSample& row = *input.sample;
    auto found = of_sample.find(row.sample.id);
    if (found == of_sample.end()) {
      bool saw = false;
      try {
        saw = data::saw_frame(exposure, catalog::frame_identity(row), row.root, row.sample);
      } catch (const core::FileError&) {
        // Unreadable: scoring it fails and records why.
      }
      found = of_sample.emplace(row.sample.id, saw).first;
    }
    if (!found->second) continue;
    ++seen.per_label[input.label];
    seen.samples.insert(row.sample.id);
  }
  return seen;
}

void refuse_seen(const BenchmarkOptions& options, const BenchmarkInputs& selected,
                 const data::TrainingExposure& exposure, const SeenPairs& seen) {
  std::size_t pairs = 0;
  std::string per_label, runs;
  for (const auto& [label, count] : seen.per_label) {
    pairs += count;
    per_label += (per_label.empty() ? "" : ", ") + label + " " + std::to_string(count);
  }
  for (const std::string& run : exposure.runs) runs += (runs.empty() ? "" : "; ") + run;
  throw core::UsageError(
      options.predictor_spec + " was trained on " + std::to_string(pairs) + " of the " +
      std::to_string(selected.inputs.size()) + " pairs to score (" +
      std::to_string(seen.samples.size()) + " samples, as clear pairs or renditions: " + per_label +
      "), by " + (runs.empty() ? std::string("its training") : runs) +
      "; score frames it did not train on, or give --allow-seen to score them anyway (the "
      "report marks those columns)");
}

}  // namespace

std::string benchmark_options_json(const BenchmarkOptions& options) {
  return recorded::options_of(options).dump();
}

BenchmarkReport run_benchmark(catalog::Catalog& catalog, Predictor& predictor,
                              const BenchmarkOptions& options) {
  if (options.name.empty()) throw core::UsageError("a benchmark needs a --name");
  if (options.name.find(',') != std::string::npos)
    throw core::UsageError("--name '" + options.name +
                           "': report --runs could never select it (a "
                           "comma separates the names there); give a name without a comma");
  options.shard.require_valid();
  if (options.force && options.shard.count > 1)
    throw core::UsageError("--force with --shard " + options.shard.text() +
                           ": a forced run starts "
                           "its benchmark from nothing, which a merge cannot do for the catalog's "
                           "items; give the shards a new --name instead");
  reset_peak_resident_memory();

  catalog::BenchmarkStore store(catalog);
  catalog::BenchmarkRecord wanted;
  wanted.name = options.name;
  wanted.predictor = options.predictor_spec;
  wanted.predictor_id = predictor.id();
  wanted.predictor_version = predictor.version();
  wanted.weights_hash = predictor.weights_hash();
  wanted.scoring = options.scoring;
  wanted.run_id = options.run_id;
  if (const auto existing = store.find(options.name); existing && !options.force)
    check_compatible(*existing, wanted);

  const BenchmarkInputs selected = collect_benchmark_inputs(catalog, options.selection);
  const SeenPairs seen = seen_pairs(selected, predictor.training_exposure());
  if (!seen.samples.empty() && !options.allow_seen)
    refuse_seen(options, selected, predictor.training_exposure(), seen);
  nlohmann::json recorded_options = recorded::options_of(options);
  recorded::add_seen_pairs(recorded_options, seen.per_label);
  // What its latencies and peak memory were measured on, for the report to say.
  recorded::add_hardware(recorded_options, describe_machine(predictor.compute_device()));
  wanted.options_json = recorded_options.dump();
  std::string unknown;
  for (const std::string& label : options.selection.labels)
    if (!selected.available_labels.count(label)) unknown += (unknown.empty() ? "" : ", ") + label;
  // A dataset's column can be empty while its label has pairs of another dataset.
  for (std::size_t i = 0; i < options.selection.label_sources.size(); ++i) {
    const LabelSource& source = options.selection.label_sources[i];
    if (source.dataset && selected.pairs_per_source[i] == 0 &&
        selected.available_labels.count(source.label))
      unknown += (unknown.empty() ? "" : ", ") + source.describe();
  }
  if (!unknown.empty() && (options.require_labels || selected.inputs.empty())) {
    std::string available;
    for (const std::string& label : selected.available_labels)
      available += (available.empty() ? "" : ", ") + label;
    throw core::UsageError("no pairs with split label " + unknown + " in this selection; the " +
                           "labels there are: " + (available.empty() ? "(none)" : available));
  }
  if (selected.inputs.empty())
    throw core::UsageError(
        "nothing to score: the selection has no pair with ground truth (see "
        "rose-synth list / status)");

  BenchmarkReport report;
  report.missing_labels = unknown;
  std::map<catalog::BenchmarkItemKey, catalog::BenchmarkItem> recorded;
  catalog.write_transaction([&] {
    report.benchmark_id = store.save(wanted);
    if (options.force)
      store.clear_items(report.benchmark_id);  // no old predictor's items remain
    else
      recorded = store.items(report.benchmark_id, /*with_counts=*/true);  // for the panels
  });

  report.without_ground_truth = selected.without_ground_truth;
  const Scope primary = options.scoring.interpolate ? Scope::kFilled : Scope::kEst;
  std::vector<const BenchmarkInput*> work, finished;
  std::set<catalog::BenchmarkItemKey> share;  // the shard's pairs, done or not
  for (const BenchmarkInput& input : selected.inputs) {
    if (!options.shard.takes(input.identity())) continue;
    share.insert({input.sample->sample.id, input.rendition_id()});
    const bool done = is_finished(recorded, new_item(input, report.benchmark_id, options.run_id));
    (done ? finished : work).push_back(&input);
  }
  const std::set<catalog::BenchmarkItemKey>* shard_share =
      options.shard.count > 1 ? &share : nullptr;
  const std::vector<KeptPrediction> kept_panels =
      kept_predictions(store, report.benchmark_id, false);
  const PanelRepair repair = panel_repair(kept_panels, recorded, primary, shard_share);
  for (const BenchmarkInput* input : finished) {
    if (repair.rescore.count({input->sample->sample.id, input->rendition_id()}))
      work.push_back(input);
    else
      ++report.already_done;
  }
  report.items = work.size();

  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;
  for (const BenchmarkInput* input : work)
    if (!adapters.count(input->sample->sample.dataset))
      adapters[input->sample->sample.dataset] =
          data::make_dataset_adapter(input->sample->sample.dataset);

  core::Progress progress("benchmark " + options.name, work.size(),
                          options.progress ? *options.progress : std::cerr,
                          options.progress == nullptr);
  std::mutex predictor_mutex;
  std::vector<catalog::BenchmarkItem> outcomes(work.size());
  std::vector<cv::Mat1f> predictions(work.size());  // from scoring to recording, then released
  PanelKeeper panels(store, report.benchmark_id, primary, kept_panels, shard_share,
                     repair.stale_panel_items);
  const auto score_one = [&](std::size_t index) {
    const BenchmarkInput& input = *work[index];
    catalog::BenchmarkItem& item = outcomes[index] =
        new_item(input, report.benchmark_id, options.run_id);
    std::string source = input.left_image().string();
    try {
      const LoadedPair pair = load_benchmark_pair(input, *adapters.at(input.sample->sample.dataset),
                                                  predictor.needs_images());
      Prediction prediction;
      {
        std::unique_lock<std::mutex> lock(predictor_mutex, std::defer_lock);
        if (!predictor.thread_safe()) lock.lock();
        const auto start = std::chrono::steady_clock::now();
        prediction = predictor.predict(pair.prediction_input);
        item.latency_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
      }
      if (!prediction.source.empty()) source = prediction.source;
      item.score = score_disparity(pair.truth, prediction.disparity, options.scoring);
      item.status = catalog::ItemStatus::kDone;
      predictions[index] = prediction.disparity;
    } catch (const core::FileError& error) {
      item.status = catalog::ItemStatus::kFailed;
      item.problem = error.what();
    } catch (const std::exception& error) {
      item.status = catalog::ItemStatus::kFailed;
      item.problem = source + ": " + error.what();
    }
  };
  const auto record_one = [&](std::size_t index) {
    catalog::BenchmarkItem& item = outcomes[index];
    panels.consider(store.record(item), item, predictions[index]);
    predictions[index].release();
    if (item.status == catalog::ItemStatus::kDone) {
      ++report.done;
    } else {
      ++report.failed;
      const std::string path = work[index]->left_image().string();
      report.failures.push_back({item.split_label, path, item.problem});
      if (options.run_id) catalog.record_problem(options.run_id, path, item.problem);
    }
    item = catalog::BenchmarkItem{};
    progress.advance();
  };
  catalog::run_recording_pipeline(catalog, work.size(),
                                  catalog::PipelineOptions{options.jobs, options.commit_every},
                                  score_one, record_one, [&](bool last) {
                                    if (last) panels.write_pending();
                                  });
  progress.finish();

  report.peak_memory_bytes = predictor.peak_device_memory().value_or(peak_resident_memory_bytes());
  if (!work.empty()) store.set_peak_memory(report.benchmark_id, report.peak_memory_bytes);
  return report;
}

}  // namespace rose::eval
