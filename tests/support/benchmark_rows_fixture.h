#pragma once

// A catalog of two street-scene samples with the benchmark rows the benchmark tests build on: a
// record of sgbm, one of a shard's run, a done item with known counts, a copy of the catalog as a
// shard starts from. Shared by the store's tests (tests/catalog) and the merge's (tests/eval).

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rose/catalog/benchmark_store.h"
#include "test_support.h"

namespace rose::testing {

class BenchmarkRowsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = index_street_scene(folder_.path(), 2);
    for (const catalog::CatalogSample& row : catalog_->samples()) samples_.push_back(row.sample.id);
  }

  static catalog::BenchmarkRecord sgbm_record(const std::string& name) {
    catalog::BenchmarkRecord record;
    record.name = name;
    record.predictor = "sgbm";
    record.predictor_id = "sgbm";
    record.predictor_version = "1";
    return record;
  }

  // The record rose-bench run --shard makes: the share is in its options.
  static catalog::BenchmarkRecord shard_record(const std::string& name, const std::string& share) {
    catalog::BenchmarkRecord record = sgbm_record(name);
    record.options_json = nlohmann::json({{"jobs", 1}, {"shard", share}}).dump();
    return record;
  }

  catalog::BenchmarkItem done_item(std::int64_t benchmark, std::int64_t sample,
                                   double abs_error_sum) {
    catalog::BenchmarkItem item;
    item.benchmark_id = benchmark;
    item.sample_id = sample;
    item.split_label = "clear";
    item.status = catalog::ItemStatus::kDone;
    item.latency_ms = 12.5;
    catalog::ErrorCounts counts;
    counts.valid = 100;
    counts.abs_error_sum = abs_error_sum;
    counts.over = {50, 40, 30, 20, 10, 5};
    counts.d1 = 18;
    item.score.at(catalog::Scope::kFilled, catalog::Region::kAll) = counts;
    item.score.at(catalog::Scope::kEst, catalog::Region::kAll) = counts;
    item.score.ground_truth_pixels = 100;
    item.score.predicted_pixels = 90;
    return item;
  }

  // A shard as rose-bench run --shard works on: a copy of the catalog as it is now.
  std::unique_ptr<catalog::Catalog> shard_copy(const std::string& name) {
    const std::filesystem::path path = folder_ / name;
    SQLite::Database(catalog_->path().string(), SQLite::OPEN_READONLY)
        .exec("VACUUM INTO '" + path.string() + "'");
    return std::make_unique<catalog::Catalog>(path);
  }

  TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
  std::vector<std::int64_t> samples_;
};

}  // namespace rose::testing
