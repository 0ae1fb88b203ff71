#pragma once

// Folding the benchmarks of shard catalogs (rose-bench run --shard i/N, each run on a copy of a
// catalog) back into that catalog: the policy of rose-bench merge, on top of the catalog's
// benchmark rows (catalog/benchmark_store.h).

#include <cstddef>
#include <filesystem>
#include <vector>

#include "rose/catalog/catalog.h"

namespace rose::eval {

// What a merge did. A shard's items that are what its copy started with, or no later than what
// the catalog has, are not written and not counted: every clean merge has them.
struct BenchmarkMergeSummary {
  std::size_t benchmarks = 0;  // named benchmarks the shards ran as shards
  std::size_t items = 0;       // items written
  // A shard's failure not written: scored after the done item the catalog has of the pair.
  std::size_t failures_not_merged = 0;
  // A shard's item not written: the catalog has no such sample (same dataset, root and left
  // path, with the same files) or rendition (same folder, with the left image the item was
  // scored on), or it was scored on files its own catalog no longer indexes.
  std::size_t unmatched = 0;
  // Benchmarks the shard catalogs hold that none of them ran as a shard (the copies' of the
  // catalog's other benchmarks): left out.
  std::size_t skipped_benchmarks = 0;
};

// Merges by benchmark name only those a shard ran as a shard (its options record "shard"), not
// the copies of the catalog's other benchmarks it holds too. Items map to the catalog's samples
// by (dataset adapter, root, left path, same files) and to its renditions by (sample, folder, the
// left image's hash the item was scored on). A failure never replaces a done item and a done item
// always replaces a failure; of two alike, the one scored later stays.
// The kept predictions of each split are the best and worst by EPE of all the candidates (the
// catalog's and every shard's), ties going to the pair a single run scores first, so a split
// keeps what one run over every pair would; the peak memory is the largest. Every shard is opened
// (migrated) and checked before anything is written, and everything is written in one
// transaction, so a bad shard changes nothing. Throws UsageError for the catalog given as a
// shard, FileError naming a shard that cannot be read or holds counts no scoring gives, and
// MismatchError naming a shard whose benchmark of a name was run with another predictor, weights
// or scoring options than the catalog's or an earlier shard's, or with other recorded options
// (selection, suite, allow_seen, ...; all but "shard", "jobs" and "hardware") than an earlier
// shard's, naming the option.
BenchmarkMergeSummary merge_benchmark_shards(catalog::Catalog& into,
                                             const std::vector<std::filesystem::path>& shard_paths);

}  // namespace rose::eval
