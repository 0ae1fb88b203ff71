#include "rose/catalog/training_log.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include "catalog_connection.h"
#include "rose/core/json_text.h"
#include "rose/data/stereo_sample.h"
#include "sqlite_error.h"

namespace rose::catalog {

namespace fs = std::filesystem;

TrainingLog::TrainingLog(Catalog& catalog) : catalog_(catalog) {}

std::int64_t TrainingLog::open_run(const fs::path& out_dir, const std::string& name,
                                   const std::string& step_kind, const nlohmann::json& recipe,
                                   std::int64_t run_id) try {
  std::int64_t id = 0;
  catalog_.write_transaction([&] {
    SQLite::Statement insert(
        catalog_connection(catalog_),
        "INSERT INTO training_runs (out_dir, name, step_kind, recipe_json, run_id) "
        "VALUES (?1, ?2, ?3, ?4, ?5) ON CONFLICT (out_dir) DO UPDATE SET name = excluded.name, "
        "step_kind = excluded.step_kind, recipe_json = excluded.recipe_json, "
        "run_id = excluded.run_id");
    insert.bind(1, out_dir.string());
    insert.bind(2, name);
    insert.bind(3, step_kind);
    insert.bind(4, recipe.dump());
    if (run_id > 0) insert.bind(5, run_id);
    insert.exec();
    SQLite::Statement query(catalog_connection(catalog_),
                            "SELECT id FROM training_runs WHERE out_dir = ?1");
    query.bind(1, out_dir.string());
    query.executeStep();
    id = query.getColumn(0).getInt64();
  });
  return id;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void TrainingLog::record_steps(std::int64_t training_run, const std::vector<LoggedStep>& steps,
                               const std::vector<LoggedCheckpoint>& checkpoints) try {
  if (steps.empty() && checkpoints.empty()) return;
  catalog_.write_transaction([&] {
    SQLite::Statement insert(
        catalog_connection(catalog_),
        "INSERT OR REPLACE INTO training_steps (training_run_id, step, loss, lr, terms_json, "
        "samples_per_s, skipped) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (const LoggedStep& step : steps) {
      insert.reset();
      insert.bind(1, training_run);
      insert.bind(2, step.step);
      insert.bind(3, step.loss);
      insert.bind(4, step.lr);
      insert.bind(5, nlohmann::json(step.terms).dump());
      insert.bind(6, step.samples_per_s);
      insert.bind(7, step.skipped ? 1 : 0);
      insert.exec();
    }
    SQLite::Statement insert_checkpoint(
        catalog_connection(catalog_),
        "INSERT OR REPLACE INTO training_checkpoints "
        "(training_run_id, step, weights_hash) VALUES (?1, ?2, ?3)");
    for (const LoggedCheckpoint& checkpoint : checkpoints) {
      insert_checkpoint.reset();
      insert_checkpoint.bind(1, training_run);
      insert_checkpoint.bind(2, checkpoint.step);
      insert_checkpoint.bind(3, checkpoint.weights_hash);
      insert_checkpoint.exec();
    }
  });
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void TrainingLog::record_validation(std::int64_t training_run, int step,
                                    const std::vector<ValidationScore>& scores) try {
  catalog_.write_transaction([&] {
    SQLite::Statement insert(
        catalog_connection(catalog_),
        "INSERT OR REPLACE INTO training_validations (training_run_id, step, split_label, pairs, "
        "epe, bad_3) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (const ValidationScore& score : scores) {
      insert.reset();
      insert.bind(1, training_run);
      insert.bind(2, step);
      insert.bind(3, score.label);
      insert.bind(4, static_cast<std::int64_t>(score.pairs));
      if (score.epe) insert.bind(5, *score.epe);
      if (score.bad_3) insert.bind(6, *score.bad_3);
      insert.exec();
    }
  });
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void TrainingLog::record_samples(std::int64_t training_run,
                                 const std::set<std::uint64_t>& identities) try {
  catalog_.write_transaction([&] {
    SQLite::Statement clear(catalog_connection(catalog_),
                            "DELETE FROM training_samples WHERE training_run_id = ?1");
    clear.bind(1, training_run);
    clear.exec();
    SQLite::Statement insert(
        catalog_connection(catalog_),
        "INSERT INTO training_samples (training_run_id, identity) VALUES (?1, ?2)");
    for (const std::uint64_t identity : identities) {
      insert.reset();
      insert.bind(1, training_run);
      insert.bind(2, data::identity_hex(identity));
      insert.exec();
    }
  });
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::set<std::uint64_t> TrainingLog::samples(std::int64_t training_run) const try {
  std::set<std::uint64_t> identities;
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT identity FROM training_samples WHERE training_run_id = ?1");
  query.bind(1, training_run);
  while (query.executeStep())
    identities.insert(data::parse_identity_hex(query.getColumn(0).getString()));
  return identities;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::vector<TrainingRunRecord> TrainingLog::runs() const try {
  std::vector<TrainingRunRecord> runs;
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT id, out_dir, name, step_kind, recipe_json FROM training_runs "
                          "ORDER BY id");
  while (query.executeStep())
    runs.push_back(
        {query.getColumn(0).getInt64(), query.getColumn(1).getString(),
         query.getColumn(2).getString(), query.getColumn(3).getString(),
         core::parse_json(query.getColumn(4).getString(), catalog_.path(),
                          "training run " + query.getColumn(2).getString() + " recipe")});
  return runs;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::vector<LoggedStep> TrainingLog::steps(std::int64_t training_run) const try {
  std::vector<LoggedStep> steps;
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT step, loss, lr, terms_json, samples_per_s, skipped "
                          "FROM training_steps WHERE training_run_id = ?1 ORDER BY step");
  query.bind(1, training_run);
  while (query.executeStep()) {
    LoggedStep step;
    step.step = query.getColumn(0).getInt();
    step.loss = query.getColumn(1).getDouble();
    step.lr = query.getColumn(2).getDouble();
    step.terms = core::parse_json(query.getColumn(3).getString(), catalog_.path(),
                                  "training step " + std::to_string(step.step) + " terms")
                     .get<std::map<std::string, double>>();
    step.samples_per_s = query.getColumn(4).getDouble();
    step.skipped = query.getColumn(5).getInt() != 0;
    steps.push_back(std::move(step));
  }
  return steps;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::map<int, std::vector<ValidationScore>> TrainingLog::validations(
    std::int64_t training_run) const try {
  std::map<int, std::vector<ValidationScore>> scores;
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT step, split_label, pairs, epe, bad_3 FROM training_validations "
                          "WHERE training_run_id = ?1 ORDER BY step, split_label");
  query.bind(1, training_run);
  while (query.executeStep()) {
    ValidationScore score;
    score.label = query.getColumn(1).getString();
    score.pairs = static_cast<std::size_t>(query.getColumn(2).getInt64());
    if (!query.getColumn(3).isNull()) score.epe = query.getColumn(3).getDouble();
    if (!query.getColumn(4).isNull()) score.bad_3 = query.getColumn(4).getDouble();
    scores[query.getColumn(0).getInt()].push_back(std::move(score));
  }
  return scores;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::optional<TrainingCheckpoint> TrainingLog::checkpoint_with(
    const std::string& weights_hash) const try {
  SQLite::Statement query(catalog_connection(catalog_),
                          "SELECT training_run_id, step FROM training_checkpoints "
                          "WHERE weights_hash = ?1 ORDER BY step DESC, training_run_id DESC "
                          "LIMIT 1");
  query.bind(1, weights_hash);
  if (!query.executeStep()) return std::nullopt;
  return TrainingCheckpoint{query.getColumn(0).getInt64(), query.getColumn(1).getInt()};
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

}  // namespace rose::catalog
