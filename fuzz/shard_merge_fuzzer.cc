// What `rose-bench merge` folds in from a shard catalog: a benchmark whose options (the input's
// text after its first 64 bytes) and whose one item's counts (the first 64 bytes, as eight
// numbers) are anyone's. The merge takes the shard or refuses it by name; it never crashes, never
// throws anything else, and what it takes is consistent.

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fuzz_input.h"
#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/catalog.h"
#include "rose/core/error.h"
#include "rose/eval/benchmark_merge.h"

namespace {

namespace fs = std::filesystem;
using namespace rose::catalog;

constexpr std::size_t kCountBytes = 8 * 8;

// A catalog holding one sample, written once; every input starts from a copy of it.
const fs::path& empty_catalog() {
  static const fs::path path = [] {
    const fs::path written = rose::fuzz::write_input("empty.db", nullptr, 0);
    fs::remove(written);
    Catalog catalog(written);
    rose::data::StereoSample sample;
    sample.dataset = "kitti2015";
    sample.split = "training";
    sample.files.left = "training/image_2/000000_10.png";
    sample.files.right = "training/image_3/000000_10.png";
    sample.width = 10;
    sample.height = 10;
    catalog.upsert_sample(catalog.ensure_dataset("kitti2015", written.parent_path()), sample, 1);
    return written;
  }();
  return path;
}

template <typename T>
T read_number(const std::uint8_t* data, std::size_t index) {
  T value;
  std::memcpy(&value, data + index * 8, sizeof value);
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < kCountBytes) return 0;
  const fs::path folder = empty_catalog().parent_path();
  const fs::path main_path = folder / "main.db", shard_path = folder / "shard.db";
  fs::copy_file(empty_catalog(), main_path, fs::copy_options::overwrite_existing);
  fs::copy_file(empty_catalog(), shard_path, fs::copy_options::overwrite_existing);
  {
    Catalog shard(shard_path);
    BenchmarkStore store(shard);
    BenchmarkRecord record;
    record.name = "b";
    record.predictor = record.predictor_id = "sgbm";
    record.predictor_version = "1";
    record.options_json = rose::fuzz::as_string(data + kCountBytes, size - kCountBytes);
    BenchmarkItem item;
    item.sample_id = shard.samples().at(0).sample.id;
    item.split_label = "clear";
    ErrorCounts counts;
    counts.valid = read_number<std::int64_t>(data, 0);
    counts.abs_error_sum = read_number<double>(data, 1);
    counts.over = {read_number<std::int64_t>(data, 2),
                   read_number<std::int64_t>(data, 3),
                   read_number<std::int64_t>(data, 4),
                   read_number<std::int64_t>(data, 5),
                   0,
                   0};
    counts.d1 = read_number<std::int64_t>(data, 6);
    item.score.at(Scope::kFilled, Region::kAll) = counts;
    item.score.ground_truth_pixels = 100;
    item.score.predicted_pixels = read_number<std::int64_t>(data, 7);
    try {
      item.benchmark_id = store.save(record);
      store.record(item);
    } catch (const rose::core::FileError&) {
      return 0;  // not even a shard could hold it (catalog errors are FileErrors)
    }
  }
  Catalog main(main_path);
  BenchmarkStore store(main);
  try {
    rose::eval::merge_benchmark_shards(main, {shard_path});
  } catch (const rose::catalog::CatalogError&) {
    throw;  // the database refused what the merge wrote: a finding, not a refused shard
  } catch (const rose::core::FileError&) {
    return 0;
  } catch (const rose::core::UsageError&) {
    return 0;
  }
  // Taken: its counts are ones a scoring can produce.
  const auto merged = store.find("b");
  if (!merged) return 0;
  for (const auto& [key, taken] : store.items(merged->id, /*with_counts=*/true)) {
    const auto& all = taken.score.at(Scope::kFilled, Region::kAll);
    if (!all) continue;
    if (all->valid < 0 || all->valid > taken.score.ground_truth_pixels ||
        !std::isfinite(all->abs_error_sum) || all->abs_error_sum < 0 || all->d1 > all->over[3])
      std::abort();
  }
  return 0;
}
