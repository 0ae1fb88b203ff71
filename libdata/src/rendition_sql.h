#pragma once

// The SQL shared by recording a rendition and merging shard catalogs: the columns in order and
// what an upsert of the same (sample, weather, severity) replaces.

#define ROSE_RENDITION_COLUMNS                                                                  \
  "sample_id, weather, severity, status, sample_revision, translator, translator_version, "    \
  "parameters_json, seed, output_root, left_path, right_path, left_hash, right_hash, "         \
  "consistency, left_change, problem, run_id, folder, sample_fingerprint, recipe_hash"

#define ROSE_RENDITION_UPSERT                                                                   \
  " ON CONFLICT (sample_id, weather, severity) DO UPDATE SET status = excluded.status, "       \
  "sample_revision = excluded.sample_revision, translator = excluded.translator, "              \
  "translator_version = excluded.translator_version, "                                         \
  "parameters_json = excluded.parameters_json, seed = excluded.seed, "                          \
  "output_root = excluded.output_root, left_path = excluded.left_path, "                        \
  "right_path = excluded.right_path, left_hash = excluded.left_hash, "                          \
  "right_hash = excluded.right_hash, consistency = excluded.consistency, "                      \
  "left_change = excluded.left_change, problem = excluded.problem, run_id = excluded.run_id, "  \
  "folder = excluded.folder, sample_fingerprint = excluded.sample_fingerprint, "                \
  "recipe_hash = excluded.recipe_hash, created_at = excluded.created_at"
