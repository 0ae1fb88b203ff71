#include "rose/translate/rendition_report.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "rendition_sql.h"
#include "rose/data/error.h"
#include "rose/data/hashing.h"
#include "rose/translate/rendition_store.h"

namespace rose::translate {
namespace fs = std::filesystem;

nlohmann::json synthesis_status(data::Catalog& catalog) {
  const auto samples = static_cast<std::int64_t>(
      catalog.samples({std::nullopt, std::nullopt, std::string("clear")}).size());
  struct Counts {
    std::int64_t done = 0, failed = 0, rejected = 0;
    std::vector<double> scores;
  };
  std::map<std::string, Counts> weathers;
  for (const RenditionRecord& r : RenditionStore(catalog).all()) {
    Counts& counts = weathers[r.weather];
    if (r.status == "done") {
      ++counts.done;
      if (r.consistency) counts.scores.push_back(*r.consistency);
    } else if (r.status == "failed") {
      ++counts.failed;
    } else if (r.status == "rejected") {
      ++counts.rejected;
    }
  }
  nlohmann::json renditions = nlohmann::json::object();
  for (auto& [weather, counts] : weathers) {
    nlohmann::json median;
    if (!counts.scores.empty()) {
      auto& s = counts.scores;
      std::sort(s.begin(), s.end());
      median = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
    }
    renditions[weather] = {{"done", counts.done},
                           {"failed", counts.failed},
                           {"rejected", counts.rejected},
                           {"pending", std::max<std::int64_t>(0, samples - counts.done - counts.failed - counts.rejected)},
                           {"consistency_median", median}};
  }
  return {{"samples", samples}, {"renditions", renditions}};
}

std::vector<VerifyProblem> verify_renditions(data::Catalog& catalog, std::size_t* checked) {
  std::vector<VerifyProblem> problems;
  std::size_t files = 0;
  for (const RenditionRecord& r : RenditionStore(catalog).all()) {
    if (r.status == "failed") continue;
    for (const auto& [relative, recorded] :
         {std::pair{r.left_path, r.left_hash}, std::pair{r.right_path, r.right_hash}}) {
      const fs::path path = fs::path(r.output_root) / relative;
      ++files;
      std::error_code ec;
      if (!fs::exists(path, ec)) {
        problems.push_back({path.string(), "missing"});
        continue;
      }
      const std::string now = data::hash_to_hex(data::hash_file(path));
      if (now != recorded)
        problems.push_back({path.string(), "checksum differs (recorded " + recorded + ", now " + now + ")"});
    }
  }
  if (checked) *checked = files;
  return problems;
}

std::size_t merge_shard_catalog(data::Catalog& catalog, const std::string& shard_path) {
  std::error_code ec;
  if (!fs::exists(shard_path, ec)) throw data::FileError(shard_path, "file does not exist");
  { data::Catalog shard(shard_path); }  // migrates it to the current schema
  SQLite::Database& db = catalog.database();
  SQLite::Statement attach(db, "ATTACH DATABASE ? AS shard");
  attach.bind(1, shard_path);
  attach.exec();
  std::size_t merged = 0;
  try {
    catalog.write_transaction([&] {
      merged = static_cast<std::size_t>(db.exec(
          "INSERT INTO renditions (" ROSE_RENDITION_COLUMNS ", created_at) "
          "SELECT m.id, r.weather, r.severity, r.status, r.sample_revision, r.translator, "
          "r.translator_version, r.parameters_json, r.seed, r.output_root, r.left_path, "
          "r.right_path, r.left_hash, r.right_hash, r.consistency, r.left_change, r.problem, "
          "NULL, r.created_at "
          "FROM shard.renditions r "
          "JOIN shard.samples ss ON ss.id = r.sample_id "
          "JOIN shard.datasets sd ON sd.id = ss.dataset_id "
          "JOIN main.datasets md ON md.adapter = sd.adapter AND md.root = sd.root "
          "JOIN main.samples m ON m.dataset_id = md.id AND m.left_path = ss.left_path "
          "WHERE true" ROSE_RENDITION_UPSERT));
    });
  } catch (...) {
    db.exec("DETACH DATABASE shard");
    throw;
  }
  db.exec("DETACH DATABASE shard");
  return merged;
}

}  // namespace rose::translate
