#include "rose/translate/rendition_store.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include "rendition_sql.h"
#include "rose/data/stored_integer.h"


namespace rose::translate {


RenditionStore::RenditionStore(data::Catalog& catalog)
    : catalog_(catalog),
      upsert_(std::make_unique<SQLite::Statement>(catalog.database(), "INSERT INTO renditions (" ROSE_RENDITION_COLUMNS ", created_at) VALUES (?1, ?2, ?3, ?4, "
          "?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, "
          "strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))" ROSE_RENDITION_UPSERT)) {}

RenditionStore::~RenditionStore() = default;

void RenditionStore::record(const RenditionRecord& r) {
  SQLite::Statement& s = *upsert_;
  s.tryReset();
  s.clearBindings();
  s.bind(1, r.sample_id);
  s.bind(2, r.weather);
  s.bind(3, r.severity);
  s.bind(4, r.status);
  s.bind(5, r.sample_revision);
  s.bind(6, r.translator);
  s.bind(7, r.translator_version);
  s.bind(8, r.parameters_json);
  s.bind(9, data::to_stored_integer(r.seed));
  s.bind(10, r.output_root);
  s.bind(11, r.left_path);
  s.bind(12, r.right_path);
  s.bind(13, r.left_hash);
  s.bind(14, r.right_hash);
  if (r.consistency) s.bind(15, *r.consistency);
  if (r.left_change) s.bind(16, *r.left_change);
  s.bind(17, r.problem);
  if (r.run_id) s.bind(18, r.run_id);
  s.bind(19, r.folder);
  s.bind(20, data::to_stored_integer(r.sample_fingerprint));
  s.bind(21, r.recipe_hash);
  s.exec();
}

bool made_from_current_files(std::uint64_t rendition_fingerprint, const data::CatalogSample& row) {
  return rendition_fingerprint != 0 && rendition_fingerprint == row.fingerprint;
}

bool is_current(const RecordedRendition& recorded, const data::CatalogSample& row,
                const std::string& recipe_hash) {
  return recorded.status != "failed" && made_from_current_files(recorded.sample_fingerprint, row) &&
         !recorded.recipe_hash.empty() && recorded.recipe_hash == recipe_hash;
}

std::map<RenditionKey, RecordedRendition> RenditionStore::recorded() const {
  SQLite::Statement query(catalog_.database(),
                          "SELECT sample_id, weather, severity, status, sample_fingerprint, "
                          "recipe_hash FROM renditions");
  std::map<RenditionKey, RecordedRendition> rows;
  while (query.executeStep())
    rows[{query.getColumn(0).getInt64(), query.getColumn(1).getString(),
          query.getColumn(2).getInt()}] = {
        query.getColumn(3).getString(),
        data::from_stored_integer(query.getColumn(4).getInt64()), query.getColumn(5).getString()};
  return rows;
}

std::vector<RenditionRecord> RenditionStore::all(const std::optional<std::string>& weather) const {
  SQLite::Statement query(
      catalog_.database(),
      "SELECT id, sample_id, weather, severity, status, sample_revision, translator, "
      "translator_version, parameters_json, seed, output_root, left_path, right_path, left_hash, "
      "right_hash, consistency, left_change, problem, run_id, folder, sample_fingerprint, "
      "recipe_hash FROM renditions " +
          std::string(weather ? "WHERE weather = ?1 " : "") + "ORDER BY weather, sample_id, severity");
  if (weather) query.bind(1, *weather);
  std::vector<RenditionRecord> rows;
  while (query.executeStep()) {
    RenditionRecord r;
    int c = 0;
    r.id = query.getColumn(c++).getInt64();
    r.sample_id = query.getColumn(c++).getInt64();
    r.weather = query.getColumn(c++).getString();
    r.severity = query.getColumn(c++).getInt();
    r.status = query.getColumn(c++).getString();
    r.sample_revision = query.getColumn(c++).getInt64();
    r.translator = query.getColumn(c++).getString();
    r.translator_version = query.getColumn(c++).getString();
    r.parameters_json = query.getColumn(c++).getString();
    r.seed = data::from_stored_integer(query.getColumn(c++).getInt64());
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
    r.sample_fingerprint = data::from_stored_integer(query.getColumn(c++).getInt64());
    r.recipe_hash = query.getColumn(c++).getString();
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace rose::translate
