#include "catalog_schema.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <string>
#include <vector>

#include "rose/core/error.h"

namespace rose::catalog {

namespace {

// Migration i (0-based) takes the schema from version i to version i + 1. Never edit a step that
// has shipped: add a new one.
const std::vector<const char*> kMigrations = {
    // 1: datasets and their samples.
    R"sql(
      CREATE TABLE datasets (
        id INTEGER PRIMARY KEY,
        adapter TEXT NOT NULL,
        root TEXT NOT NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        UNIQUE (adapter, root));
      CREATE TABLE samples (
        id INTEGER PRIMARY KEY,
        dataset_id INTEGER NOT NULL REFERENCES datasets(id) ON DELETE CASCADE,
        split TEXT NOT NULL,
        sequence TEXT NOT NULL,
        frame TEXT NOT NULL,
        weather TEXT NOT NULL,
        left_path TEXT NOT NULL,
        right_path TEXT NOT NULL,
        disparity_path TEXT,
        width INTEGER NOT NULL,
        height INTEGER NOT NULL,
        fx REAL, fy REAL, cx REAL, cy REAL, baseline_m REAL, doffs REAL,
        UNIQUE (dataset_id, left_path));
    )sql",
    // 2: every ground-truth and mask file, change detection, runs and their problems.
    R"sql(
      ALTER TABLE samples ADD COLUMN disparity_noc_path TEXT;
      ALTER TABLE samples ADD COLUMN disparity_right_path TEXT;
      ALTER TABLE samples ADD COLUMN noc_mask_path TEXT;
      ALTER TABLE samples ADD COLUMN object_map_path TEXT;
      ALTER TABLE samples ADD COLUMN depth_path TEXT;
      ALTER TABLE samples ADD COLUMN calibration_path TEXT;
      ALTER TABLE samples ADD COLUMN disparity_scale REAL NOT NULL DEFAULT 256;
      -- 0 = unknown: the next index re-inspects the sample.
      ALTER TABLE samples ADD COLUMN fingerprint INTEGER NOT NULL DEFAULT 0;
      ALTER TABLE samples ADD COLUMN revision INTEGER NOT NULL DEFAULT 1;
      CREATE INDEX samples_by_split ON samples (dataset_id, split, weather);
      CREATE TABLE runs (
        id INTEGER PRIMARY KEY,
        tool TEXT NOT NULL,
        tool_version TEXT NOT NULL,
        command_line TEXT NOT NULL,
        options_json TEXT NOT NULL,
        started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        finished_at TEXT,
        status TEXT NOT NULL DEFAULT 'running',
        summary_json TEXT);
      CREATE TABLE run_problems (
        id INTEGER PRIMARY KEY,
        run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
        path TEXT NOT NULL,
        problem TEXT NOT NULL);
    )sql",
    // 3: renditions, the synthesised adverse versions of samples, with their provenance.
    R"sql(
      CREATE TABLE renditions (
        id INTEGER PRIMARY KEY,
        sample_id INTEGER NOT NULL REFERENCES samples(id) ON DELETE CASCADE,
        weather TEXT NOT NULL,
        severity INTEGER NOT NULL,
        status TEXT NOT NULL CHECK (status IN ('done', 'failed', 'rejected')),
        sample_revision INTEGER NOT NULL,
        translator TEXT NOT NULL,
        translator_version TEXT NOT NULL,
        parameters_json TEXT NOT NULL,
        seed INTEGER NOT NULL,
        output_root TEXT,
        left_path TEXT,
        right_path TEXT,
        left_hash TEXT,
        right_hash TEXT,
        consistency REAL,
        left_change REAL,
        problem TEXT,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        UNIQUE (sample_id, weather, severity));
      CREATE INDEX renditions_by_weather ON renditions (weather, status);
    )sql",
    // 4: benchmarks: one row per named benchmark run of a predictor, one item per scored pair
    // (a sample's own images, or one of its renditions), and the raw error counts of each item
    // per region, from which every aggregation is made.
    R"sql(
      CREATE TABLE benchmarks (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL UNIQUE,
        predictor TEXT NOT NULL,
        predictor_id TEXT NOT NULL,
        predictor_version TEXT NOT NULL,
        options_json TEXT NOT NULL,
        peak_memory_bytes INTEGER,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
      CREATE TABLE benchmark_items (
        id INTEGER PRIMARY KEY,
        benchmark_id INTEGER NOT NULL REFERENCES benchmarks(id) ON DELETE CASCADE,
        sample_id INTEGER NOT NULL REFERENCES samples(id) ON DELETE CASCADE,
        rendition_id INTEGER NOT NULL DEFAULT 0,  -- 0: the sample's own images
        split_label TEXT NOT NULL,                -- "clear", "rainy", "syn-fog", ...
        status TEXT NOT NULL CHECK (status IN ('done', 'failed')),
        sample_revision INTEGER NOT NULL,
        input_hash TEXT NOT NULL DEFAULT '',      -- the rendition's left-image hash
        ground_truth_pixels INTEGER,              -- GT pixels of region "all"
        predicted_pixels INTEGER,                 -- of those, the ones the prediction covered
        latency_ms REAL,
        problem TEXT,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        UNIQUE (benchmark_id, sample_id, rendition_id));
      CREATE INDEX benchmark_items_by_label ON benchmark_items (benchmark_id, split_label);
      CREATE TABLE benchmark_counts (
        item_id INTEGER NOT NULL REFERENCES benchmark_items(id) ON DELETE CASCADE,
        region TEXT NOT NULL,                     -- all, noc, occ, fg, bg, noc-fg, noc-bg
        scope TEXT NOT NULL CHECK (scope IN ('filled', 'est')),
        valid INTEGER NOT NULL,
        abs_error_sum REAL NOT NULL,
        over_0_5 INTEGER NOT NULL, over_1 INTEGER NOT NULL, over_2 INTEGER NOT NULL,
        over_3 INTEGER NOT NULL, over_4 INTEGER NOT NULL, over_5 INTEGER NOT NULL,
        d1 INTEGER NOT NULL,
        PRIMARY KEY (item_id, region, scope)) WITHOUT ROWID;
    )sql",
    // 5: what makes a rendition current, independent of this catalog's row ids and revisions:
    // the fingerprint of the source files it was made from and a hash of everything else that
    // determines its bytes (translator, parameters, seed, output root, folder, format); the
    // folder it was written to; and the process of each run, so that a killed run can be told
    // from a live one.
    R"sql(
      ALTER TABLE renditions ADD COLUMN sample_fingerprint INTEGER NOT NULL DEFAULT 0;
      ALTER TABLE renditions ADD COLUMN recipe_hash TEXT NOT NULL DEFAULT '';
      ALTER TABLE renditions ADD COLUMN folder TEXT NOT NULL DEFAULT '';
      UPDATE renditions SET
        sample_fingerprint = coalesce((SELECT s.fingerprint FROM samples s
                                       WHERE s.id = renditions.sample_id
                                         AND s.revision = renditions.sample_revision), 0),
        folder = CASE WHEN instr(left_path, '/') > 0
                      THEN substr(left_path, 1, instr(left_path, '/') - 1) ELSE '' END;
      ALTER TABLE runs ADD COLUMN pid INTEGER;
      ALTER TABLE runs ADD COLUMN host TEXT;
    )sql",
    // 6: training runs (rose-train): one row per output folder, the loss of every logged step
    // and the validation scores per weather split.
    R"sql(
      CREATE TABLE training_runs (
        id INTEGER PRIMARY KEY,
        out_dir TEXT NOT NULL UNIQUE,             -- absolute
        name TEXT NOT NULL,
        step_kind TEXT NOT NULL,                  -- pretrain, photometric, self, distill
        recipe_json TEXT NOT NULL,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
      CREATE TABLE training_steps (
        training_run_id INTEGER NOT NULL REFERENCES training_runs(id) ON DELETE CASCADE,
        step INTEGER NOT NULL,                    -- 1-based: the number of updates done
        loss REAL NOT NULL,
        lr REAL NOT NULL,
        terms_json TEXT NOT NULL,
        samples_per_s REAL NOT NULL,
        skipped INTEGER NOT NULL,
        PRIMARY KEY (training_run_id, step)) WITHOUT ROWID;
      CREATE TABLE training_validations (
        training_run_id INTEGER NOT NULL REFERENCES training_runs(id) ON DELETE CASCADE,
        step INTEGER NOT NULL,
        split_label TEXT NOT NULL,
        pairs INTEGER NOT NULL,
        epe REAL,
        bad_3 REAL,
        PRIMARY KEY (training_run_id, step, split_label)) WITHOUT ROWID;
    )sql",
    // 7: the split label each rendition is scored under, recorded when it is made (rows from
    // before are named from their folder, which data/rendition_name.h makes from the same parts);
    // a benchmark's scoring options in typed columns; and the predictions a report shows, kept
    // when they are scored.
    R"sql(
      ALTER TABLE renditions ADD COLUMN split_label TEXT NOT NULL DEFAULT '';
      UPDATE renditions SET split_label = CASE
          WHEN instr(folder, '_') > 0
          THEN 'syn-' || substr(folder, 1, instr(folder, '_') - 1) || '-' ||
               substr(folder, instr(folder, '_') + 1)
          ELSE 'syn-' || folder END
        WHERE folder != '';
      ALTER TABLE benchmarks ADD COLUMN max_disparity REAL;
      ALTER TABLE benchmarks ADD COLUMN interpolate INTEGER NOT NULL DEFAULT 1;
      UPDATE benchmarks SET
        max_disparity = json_extract(options_json, '$.max_disp'),
        interpolate = coalesce(json_extract(options_json, '$.interpolate'), 1)
        WHERE json_valid(options_json);
      CREATE TABLE benchmark_panels (
        benchmark_id INTEGER NOT NULL REFERENCES benchmarks(id) ON DELETE CASCADE,
        split_label TEXT NOT NULL,
        rank TEXT NOT NULL CHECK (rank IN ('best', 'worst')),
        item_id INTEGER NOT NULL REFERENCES benchmark_items(id) ON DELETE CASCADE,
        epe REAL NOT NULL,
        disparity_scale REAL NOT NULL,            -- the PNG holds round(scale x disparity)
        prediction_png BLOB NOT NULL,             -- 16-bit grey, 0 = no prediction
        PRIMARY KEY (benchmark_id, split_label, rank)) WITHOUT ROWID;
    )sql",
    // 8: the consistency of the pair as written beside that of its scene-attached part (the
    // `consistency` column, which --max-inconsistency filters on).
    R"sql(
      ALTER TABLE renditions ADD COLUMN pair_consistency REAL;
    )sql",
    // 9: a rendition's identity is its folder, which names the weather, a severity other than the
    // preset's default and, for a network, the translator: two networks for the same weather (both
    // at severity 0) no longer replace each other's rows. SQLite cannot change a constraint in
    // place, so the table is rebuilt with its row ids (benchmark items refer to them). What cannot
    // be carried over: failures from before schema 5, which have no folder and no files (the next
    // run redoes them); rows whose sample is gone (a file edited with foreign keys off); and, where
    // the old key let two rows share a folder (a preset's default severity changed between runs),
    // all but the one that wrote the folder's files last: the newest that did not fail.
    R"sql(
      CREATE TABLE renditions_by_folder (
        id INTEGER PRIMARY KEY,
        sample_id INTEGER NOT NULL REFERENCES samples(id) ON DELETE CASCADE,
        weather TEXT NOT NULL,
        severity INTEGER NOT NULL,
        status TEXT NOT NULL CHECK (status IN ('done', 'failed', 'rejected')),
        sample_revision INTEGER NOT NULL,
        translator TEXT NOT NULL,
        translator_version TEXT NOT NULL,
        parameters_json TEXT NOT NULL,
        seed INTEGER NOT NULL,
        output_root TEXT,
        left_path TEXT,
        right_path TEXT,
        left_hash TEXT,
        right_hash TEXT,
        consistency REAL,
        left_change REAL,
        problem TEXT,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        sample_fingerprint INTEGER NOT NULL DEFAULT 0,
        recipe_hash TEXT NOT NULL DEFAULT '',
        folder TEXT NOT NULL,
        split_label TEXT NOT NULL DEFAULT '',
        pair_consistency REAL,
        UNIQUE (sample_id, folder));
      INSERT INTO renditions_by_folder (
          id, sample_id, weather, severity, status, sample_revision, translator,
          translator_version, parameters_json, seed, output_root, left_path, right_path,
          left_hash, right_hash, consistency, left_change, problem, run_id, created_at,
          sample_fingerprint, recipe_hash, folder, split_label, pair_consistency)
        SELECT id, sample_id, weather, severity, status, sample_revision, translator,
          translator_version, parameters_json, seed, output_root, left_path, right_path,
          left_hash, right_hash, consistency, left_change, problem,
          CASE WHEN run_id IN (SELECT id FROM runs) THEN run_id END, created_at,
          sample_fingerprint, recipe_hash, folder, split_label, pair_consistency
        FROM (SELECT *, row_number() OVER (
                          PARTITION BY sample_id, folder
                          ORDER BY status = 'failed', created_at DESC, id DESC) AS newest
              FROM renditions
              WHERE folder != '' AND sample_id IN (SELECT id FROM samples))
        WHERE newest = 1;
      DROP TABLE renditions;
      ALTER TABLE renditions_by_folder RENAME TO renditions;
      CREATE INDEX renditions_by_weather ON renditions (weather, status);
    )sql",
    // 10: the frames a training run drew from, by identity (data/sample_inspection.h: a hash of
    // the dataset and the left image's size and first bytes, the same in every catalog), so that
    // a benchmark can tell them.
    R"sql(
      CREATE TABLE training_samples (
        training_run_id INTEGER NOT NULL REFERENCES training_runs(id) ON DELETE CASCADE,
        identity TEXT NOT NULL,                   -- 16 hex digits
        PRIMARY KEY (training_run_id, identity)) WITHOUT ROWID;
    )sql",
    // 11: where a rendition's depth came from: the sample's ground truth (every rendition before)
    // or a predictor's estimate from the clear pair.
    R"sql(
      ALTER TABLE renditions ADD COLUMN depth_source TEXT NOT NULL DEFAULT 'gt';
    )sql",
    // 12: what ties a benchmark to the training that made its weights: the hash of the weights
    // each benchmark scored and of each checkpoint a training run wrote (model::weights_hash).
    R"sql(
      ALTER TABLE benchmarks ADD COLUMN weights_hash TEXT;  -- NULL: no weights, or scored before
      CREATE TABLE training_checkpoints (
        training_run_id INTEGER NOT NULL REFERENCES training_runs(id) ON DELETE CASCADE,
        step INTEGER NOT NULL,
        weights_hash TEXT NOT NULL,
        PRIMARY KEY (training_run_id, step)) WITHOUT ROWID;
      CREATE INDEX training_checkpoints_by_weights ON training_checkpoints (weights_hash);
    )sql",
    // 13: the view consistency of a rendition beside its other two scores: of the scene-attached
    // part with its off-surface content and its light judged too (stereo_consistency.h). NULL
    // for the renditions recorded before, until a run re-scores them (--force).
    R"sql(
      ALTER TABLE renditions ADD COLUMN view_consistency REAL;
    )sql",
    // 14: what a sample's left image shows (data::frame_identity: a hash of its decoded pixels),
    // recorded at indexing, so that the leakage guard knows a frame by its pixels, not its bytes;
    // NULL until the next index of a catalog made before. training_samples holds these from now on
    // (the older rows are file-head identities, data::file_head_identity).
    R"sql(
      ALTER TABLE samples ADD COLUMN frame_identity INTEGER;
    )sql",
    // 15: the sizes of a rendition's files as written, which a rerun checks on disk before it
    // takes the rendition as done (NULL for the rows before: their files are checked to exist).
    R"sql(
      ALTER TABLE renditions ADD COLUMN left_bytes INTEGER;
      ALTER TABLE renditions ADD COLUMN right_bytes INTEGER;
    )sql",
};

}  // namespace

int migrate_catalog(SQLite::Database& database, int newest_version) {
  int version = database.execAndGet("PRAGMA user_version").getInt();
  if (version > static_cast<int>(kMigrations.size()) || version > newest_version)
    throw core::FileError(database.getFilename(),
                          "catalog schema version " + std::to_string(version) +
                              " is newer than this toolkit understands (" +
                              std::to_string(newest_version) + "); update the toolkit");
  while (version < newest_version) {
    SQLite::Transaction transaction(database);
    database.exec(kMigrations.at(static_cast<std::size_t>(version)));
    ++version;
    database.exec("PRAGMA user_version = " + std::to_string(version));
    transaction.commit();
  }
  return version;
}

}  // namespace rose::catalog
