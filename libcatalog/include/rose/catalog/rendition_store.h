#pragma once

// The catalog's renditions table: one row per (sample, folder), with what made it
// (translator, version, parameters, seed), where it is (output root and relative paths), its
// checksums and its stereo-consistency score, or the reason it failed.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rose/catalog/catalog.h"

namespace SQLite {
class Statement;
}

namespace rose::catalog {

enum class RenditionStatus { kDone, kFailed, kRejected };

// "done", "failed", "rejected": the names the catalog stores and the tools print.
const char* rendition_status_name(RenditionStatus status);
// Throws std::invalid_argument for any other name.
RenditionStatus rendition_status_from_name(const std::string& name);

struct RenditionRecord {
  std::int64_t id = 0;  // row id; 0 before it is recorded
  std::int64_t sample_id = 0;
  std::string weather;
  int severity = 0;
  RenditionStatus status = RenditionStatus::kDone;
  std::int64_t sample_revision = 1;
  std::string translator;
  std::string translator_version;
  std::string parameters_json = "{}";
  std::uint64_t seed = 0;
  std::string output_root;  // absolute
  std::string folder;       // below output_root, its identity: rendition_name.h
  std::string split_label;  // what it is scored under ("syn-fog", ...): rendition_name.h
  std::uint64_t sample_fingerprint = 0;  // of the sample's files it was made from
  std::string recipe_hash;               // of everything else that determines its bytes
  std::string left_path;                 // relative to output_root; empty when failed
  std::string right_path;
  std::string left_hash;  // XXH3-64 hex of the file
  std::string right_hash;
  std::optional<double> consistency;       // of the scene-attached part (stereo_consistency.h)
  std::optional<double> pair_consistency;  // of the pair as written, per-view effects included
  // Of the scene-attached part with its off-surface content (streaks, flakes, reflections, halos)
  // and its light judged too: how far the two views disagree, in every weather. None where the
  // rendition was recorded before this score (schema 13) or has nothing to judge.
  std::optional<double> view_consistency;
  // Where a physics translator took its depth from: "gt" (the sample's ground truth) or the
  // predictor that estimated it from the clear pair ("sgbm", ...); "" for a network translator.
  std::string depth_source = "gt";
  std::optional<double> left_change;
  // The files' sizes in bytes as written (none for a failed rendition, or one recorded before
  // schema 15): what a rerun checks on disk before it takes the rendition as done.
  std::optional<std::int64_t> left_bytes;
  std::optional<std::int64_t> right_bytes;
  std::string problem;  // why it failed
  std::int64_t run_id = 0;
};

// A rendition's identity: its sample and its folder, which names the weather, the severity and,
// for a network, the translator (rendition_name.h), so that two networks for one weather coexist.
using RenditionKey = std::pair<std::int64_t, std::string>;

// What decides whether a recorded rendition is still current.
struct RecordedRendition {
  RenditionStatus status = RenditionStatus::kDone;
  std::uint64_t sample_fingerprint = 0;
  std::string recipe_hash;
  std::string output_root;  // where its files are, as recorded
  std::string left_path;
  std::string right_path;
  std::optional<std::int64_t> left_bytes;  // none: recorded before sizes were (schema 15)
  std::optional<std::int64_t> right_bytes;
};

// Whether a rendition was made from the sample's files as the catalog now indexes them (the
// fingerprint is the same in every catalog that indexed the same files, unlike revisions).
bool made_from_current_files(std::uint64_t rendition_fingerprint, const CatalogSample& row);

// What of a full record decides whether it is current.
RecordedRendition recorded_of(const RenditionRecord& record);

// Whether a rendition's files are on disk as recorded: both there, regular files, and of the sizes
// written (where recorded). Cheap (two stat calls); `rose-synth verify` checks their hashes.
bool files_on_disk(const RecordedRendition& recorded);

// Whether a recorded rendition was made as a run would make it now: not failed, made from the
// current files, with the same recipe (translator and version, parameters, seed, output root and
// folder, format, rejection threshold).
bool made_as_now(const RecordedRendition& recorded, const CatalogSample& row,
                 const std::string& recipe_hash);

// made_as_now, and its files on disk as written (files_on_disk): what a run skips.
bool is_current(const RecordedRendition& recorded, const CatalogSample& row,
                const std::string& recipe_hash);

class RenditionStore {
 public:
  explicit RenditionStore(Catalog& catalog);
  ~RenditionStore();

  // Inserts or replaces the row of (sample, folder).
  void record(const RenditionRecord& record);
  // What decides whether each recorded rendition is current, by identity.
  std::map<RenditionKey, RecordedRendition> recorded() const;
  std::vector<RenditionRecord> all(const std::optional<std::string>& weather = std::nullopt) const;

  // Copies the renditions of the shard catalog at `shard_path` into this catalog, matching
  // samples by (dataset, root, left path); returns how many rows were merged. A shard's failure
  // never replaces a rendition this catalog has. The shard is migrated to the current schema first.
  std::size_t merge_shard(const std::string& shard_path);

 private:
  Catalog& catalog_;
  std::unique_ptr<SQLite::Statement> upsert_;  // prepared once, reused
};

}  // namespace rose::catalog
