#include "rose/catalog/rendition_store.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <sys/stat.h>

#include <stdexcept>

#include "catalog_connection.h"
#include "rose/core/error.h"
#include "sqlite_error.h"
#include "stored_integer.h"

namespace rose::catalog {

namespace {

// The columns a rendition is written with, in the order of record()'s bindings, and what an
// upsert of the same (sample, folder) replaces: shared by record() and merge_shard().
const std::string kWrittenColumns =
    "sample_id, weather, severity, status, sample_revision, translator, translator_version, "
    "parameters_json, seed, output_root, left_path, right_path, left_hash, right_hash, "
    "consistency, left_change, problem, run_id, folder, sample_fingerprint, recipe_hash, "
    "split_label, pair_consistency, depth_source, view_consistency, left_bytes, right_bytes, "
    "created_at";
const std::string kUpsert =
    " ON CONFLICT (sample_id, folder) DO UPDATE SET weather = excluded.weather, "
    "severity = excluded.severity, status = excluded.status, "
    "sample_revision = excluded.sample_revision, translator = excluded.translator, "
    "translator_version = excluded.translator_version, "
    "parameters_json = excluded.parameters_json, seed = excluded.seed, "
    "output_root = excluded.output_root, left_path = excluded.left_path, "
    "right_path = excluded.right_path, left_hash = excluded.left_hash, "
    "right_hash = excluded.right_hash, consistency = excluded.consistency, "
    "left_change = excluded.left_change, problem = excluded.problem, run_id = excluded.run_id, "
    "folder = excluded.folder, sample_fingerprint = excluded.sample_fingerprint, "
    "recipe_hash = excluded.recipe_hash, split_label = excluded.split_label, "
    "pair_consistency = excluded.pair_consistency, depth_source = excluded.depth_source, "
    "view_consistency = excluded.view_consistency, left_bytes = excluded.left_bytes, "
    "right_bytes = excluded.right_bytes, created_at = excluded.created_at";

// A row's status; a value the schema's CHECK would refuse (a file edited by hand) names the row.
RenditionStatus stored_status(const Catalog& catalog, std::int64_t id, const std::string& name) {
  try {
    return rendition_status_from_name(name);
  } catch (const std::invalid_argument& error) {
    throw core::FileError(catalog.path(), "rendition " + std::to_string(id) + ": " + error.what());
  }
}

}  // namespace

const char* rendition_status_name(RenditionStatus status) {
  switch (status) {
    case RenditionStatus::kDone:
      return "done";
    case RenditionStatus::kFailed:
      return "failed";
    case RenditionStatus::kRejected:
      return "rejected";
  }
  return "done";
}

RenditionStatus rendition_status_from_name(const std::string& name) {
  for (const RenditionStatus status :
       {RenditionStatus::kDone, RenditionStatus::kFailed, RenditionStatus::kRejected})
    if (name == rendition_status_name(status)) return status;
  throw std::invalid_argument("unknown rendition status '" + name + "'");
}

RenditionStore::RenditionStore(Catalog& catalog) try
    : catalog_(catalog),
      upsert_(std::make_unique<SQLite::Statement>(
          catalog_connection(catalog),
          "INSERT INTO renditions (" + kWrittenColumns +
              ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, "
              "?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, "
              "?25, ?26, ?27, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))" +
              kUpsert)) {
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog.path(), error);
}

RenditionStore::~RenditionStore() = default;

void RenditionStore::record(const RenditionRecord& r) try {
  if (r.folder.empty())
    throw std::invalid_argument("a rendition of sample " + std::to_string(r.sample_id) +
                                " has no folder, which is its identity");
  SQLite::Statement& s = *upsert_;
  s.tryReset();
  s.clearBindings();
  s.bind(1, r.sample_id);
  s.bind(2, r.weather);
  s.bind(3, r.severity);
  s.bind(4, rendition_status_name(r.status));
  s.bind(5, r.sample_revision);
  s.bind(6, r.translator);
  s.bind(7, r.translator_version);
  s.bind(8, r.parameters_json);
  s.bind(9, to_stored_integer(r.seed));
  s.bind(10, r.output_root);
  s.bind(11, r.left_path);
  s.bind(12, r.right_path);
  s.bind(13, r.left_hash);
  s.bind(14, r.right_hash);
  if (r.consistency) s.bind(15, *r.consistency);
  if (r.left_change) s.bind(16, *r.left_change);
  s.bind(17, core::stored_problem(r.problem));
  if (r.run_id) s.bind(18, r.run_id);
  s.bind(19, r.folder);
  s.bind(20, to_stored_integer(r.sample_fingerprint));
  s.bind(21, r.recipe_hash);
  s.bind(22, r.split_label);
  if (r.pair_consistency) s.bind(23, *r.pair_consistency);
  s.bind(24, r.depth_source);
  if (r.view_consistency) s.bind(25, *r.view_consistency);
  if (r.left_bytes) s.bind(26, *r.left_bytes);
  if (r.right_bytes) s.bind(27, *r.right_bytes);
  s.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

bool made_from_current_files(std::uint64_t rendition_fingerprint, const CatalogSample& row) {
  return rendition_fingerprint != 0 && rendition_fingerprint == row.fingerprint;
}

RecordedRendition recorded_of(const RenditionRecord& r) {
  return {r.status,    r.sample_fingerprint, r.recipe_hash, r.output_root,
          r.left_path, r.right_path,         r.left_bytes,  r.right_bytes};
}

bool files_on_disk(const RecordedRendition& recorded) {
  if (recorded.status == RenditionStatus::kFailed) return true;  // it has none
  const std::pair<const std::string*, const std::optional<std::int64_t>*> files[] = {
      {&recorded.left_path, &recorded.left_bytes}, {&recorded.right_path, &recorded.right_bytes}};
  for (const auto& [path, bytes] : files) {
    if (path->empty()) return false;
    struct stat info {};
    const std::filesystem::path file = std::filesystem::path(recorded.output_root) / *path;
    if (::stat(file.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return false;
    if (*bytes && info.st_size != **bytes) return false;
  }
  return true;
}

bool made_as_now(const RecordedRendition& recorded, const CatalogSample& row,
                 const std::string& recipe_hash) {
  return recorded.status != RenditionStatus::kFailed &&
         made_from_current_files(recorded.sample_fingerprint, row) &&
         !recorded.recipe_hash.empty() && recorded.recipe_hash == recipe_hash;
}

bool is_current(const RecordedRendition& recorded, const CatalogSample& row,
                const std::string& recipe_hash) {
  return made_as_now(recorded, row, recipe_hash) && files_on_disk(recorded);
}

std::map<RenditionKey, RecordedRendition> RenditionStore::recorded() const try {
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT sample_id, folder, status, sample_fingerprint, recipe_hash, id, "
                          "output_root, left_path, right_path, left_bytes, right_bytes "
                          "FROM renditions");
  std::map<RenditionKey, RecordedRendition> rows;
  const auto optional_integer = [](const SQLite::Column& column) -> std::optional<std::int64_t> {
    if (column.isNull()) return std::nullopt;
    return column.getInt64();
  };
  while (query.executeStep())
    rows[{query.getColumn(0).getInt64(), query.getColumn(1).getString()}] = {
        stored_status(catalog_, query.getColumn(5).getInt64(), query.getColumn(2).getString()),
        from_stored_integer(query.getColumn(3).getInt64()),
        query.getColumn(4).getString(),
        query.getColumn(6).getString(),
        query.getColumn(7).getString(),
        query.getColumn(8).getString(),
        optional_integer(query.getColumn(9)),
        optional_integer(query.getColumn(10))};
  return rows;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::vector<RenditionRecord> RenditionStore::all(const std::optional<std::string>& weather) const
    try {
  SQLite::Statement query(
      catalog_connection(catalog_),
      "SELECT id, sample_id, weather, severity, status, sample_revision, translator, "
      "translator_version, parameters_json, seed, output_root, left_path, right_path, left_hash, "
      "right_hash, consistency, left_change, problem, run_id, folder, sample_fingerprint, "
      "recipe_hash, split_label, pair_consistency, depth_source, view_consistency, left_bytes, "
      "right_bytes FROM renditions " +
          std::string(weather ? "WHERE weather = ?1 " : "") +
          "ORDER BY weather, sample_id, severity, folder");
  if (weather) query.bind(1, *weather);
  std::vector<RenditionRecord> rows;
  while (query.executeStep()) {
    RenditionRecord r;
    int c = 0;
    r.id = query.getColumn(c++).getInt64();
    r.sample_id = query.getColumn(c++).getInt64();
    r.weather = query.getColumn(c++).getString();
    r.severity = query.getColumn(c++).getInt();
    r.status = stored_status(catalog_, r.id, query.getColumn(c++).getString());
    r.sample_revision = query.getColumn(c++).getInt64();
    r.translator = query.getColumn(c++).getString();
    r.translator_version = query.getColumn(c++).getString();
    r.parameters_json = query.getColumn(c++).getString();
    r.seed = from_stored_integer(query.getColumn(c++).getInt64());
    r.output_root = query.getColumn(c++).getString();
    r.left_path = query.getColumn(c++).getString();
    r.right_path = query.getColumn(c++).getString();
    r.left_hash = query.getColumn(c++).getString();
    r.right_hash = query.getColumn(c++).getString();
    if (!query.getColumn(c).isNull()) r.consistency = query.getColumn(c).getDouble();
    ++c;
    if (!query.getColumn(c).isNull()) r.left_change = query.getColumn(c).getDouble();
    ++c;
    r.problem = query.getColumn(c++).getString();
    r.run_id = query.getColumn(c++).getInt64();
    r.folder = query.getColumn(c++).getString();
    r.sample_fingerprint = from_stored_integer(query.getColumn(c++).getInt64());
    r.recipe_hash = query.getColumn(c++).getString();
    r.split_label = query.getColumn(c++).getString();
    if (!query.getColumn(c).isNull()) r.pair_consistency = query.getColumn(c).getDouble();
    ++c;
    r.depth_source = query.getColumn(c++).getString();
    if (!query.getColumn(c).isNull()) r.view_consistency = query.getColumn(c).getDouble();
    ++c;
    if (!query.getColumn(c).isNull()) r.left_bytes = query.getColumn(c).getInt64();
    ++c;
    if (!query.getColumn(c).isNull()) r.right_bytes = query.getColumn(c).getInt64();
    ++c;
    rows.push_back(std::move(r));
  }
  return rows;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::size_t RenditionStore::merge_shard(const std::string& shard_path) try {
  Catalog& catalog = catalog_;
  Catalog::require_existing(shard_path);
  std::error_code ec;
  if (std::filesystem::equivalent(shard_path, catalog.path(), ec))
    throw core::UsageError("the shard " + shard_path + " is the catalog it would be merged into");
  { Catalog shard(shard_path); }  // migrates it to the current schema
  SQLite::Database& db = catalog_connection(catalog);
  SQLite::Statement attach(db, "ATTACH DATABASE ? AS shard");
  attach.bind(1, shard_path);
  attach.exec();
  std::size_t merged = 0;
  try {
    catalog.write_transaction([&] {
      try {
        merged = static_cast<std::size_t>(db.exec(
            "INSERT INTO renditions (" + kWrittenColumns +
            ") "
            "SELECT m.id, r.weather, r.severity, r.status, m.revision, r.translator, "
            "r.translator_version, r.parameters_json, r.seed, r.output_root, r.left_path, "
            "r.right_path, r.left_hash, r.right_hash, r.consistency, r.left_change, r.problem, "
            "NULL, r.folder, r.sample_fingerprint, r.recipe_hash, r.split_label, "
            "r.pair_consistency, "
            "r.depth_source, r.view_consistency, r.left_bytes, r.right_bytes, r.created_at "
            "FROM shard.renditions r "
            "JOIN shard.samples ss ON ss.id = r.sample_id "
            "JOIN shard.datasets sd ON sd.id = ss.dataset_id "
            "JOIN main.datasets md ON md.adapter = sd.adapter AND md.root = sd.root "
            "JOIN main.samples m ON m.dataset_id = md.id AND m.left_path = ss.left_path "
            "WHERE true" +
            kUpsert +
            // A shard's failure never replaces a rendition this catalog already has.
            " WHERE NOT (excluded.status = 'failed' AND renditions.status != 'failed')"));
      } catch (const SQLite::Exception& error) {
        throw_catalog_error(catalog.path(), error, "merging the shard " + shard_path);
      }
    });
  } catch (...) {
    db.tryExec("DETACH DATABASE shard");  // the merge's own error is the one to report
    throw;
  }
  db.exec("DETACH DATABASE shard");
  return merged;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

}  // namespace rose::catalog
