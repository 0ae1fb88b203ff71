// The batch-job shape: every item processed once, recorded one at a time inside write
// transactions, and what finished before a failure is kept.

#include "rose/catalog/recording_pipeline.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "catalog_connection.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

using testing::TemporaryFolder;

TEST(RecordingPipeline, RecordsEveryItemOnceInsideATransactionNeverTwoAtATime) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  constexpr std::size_t kCount = 200;
  std::vector<int> produced(kCount, 0);
  std::atomic<int> recording{0};
  std::multiset<std::size_t> recorded;
  bool overlapped = false, outside_transaction = false;
  run_recording_pipeline(
      catalog, kCount, PipelineOptions{4, 7},
      [&](std::size_t i) { produced[i] = static_cast<int>(i) * 2; },
      [&](std::size_t i) {
        if (recording.fetch_add(1) != 0) overlapped = true;
        if (sqlite3_get_autocommit(catalog_connection(catalog).getHandle()) != 0)
          outside_transaction = true;
        EXPECT_EQ(produced[i], static_cast<int>(i) * 2);  // recorded after it was processed
        recorded.insert(i);
        recording.fetch_sub(1);
      });
  EXPECT_FALSE(overlapped);
  EXPECT_FALSE(outside_transaction);
  ASSERT_EQ(recorded.size(), kCount);
  for (std::size_t i = 0; i < kCount; ++i) EXPECT_EQ(recorded.count(i), 1u) << i;
}

TEST(RecordingPipeline, WhatFinishedBeforeAFailureIsRecordedAndTheErrorPropagates) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  catalog_connection(catalog).exec("CREATE TABLE done_items (i INTEGER PRIMARY KEY)");
  std::set<std::size_t> processed;
  std::mutex mutex;
  EXPECT_THROW(run_recording_pipeline(
                   catalog, 50, PipelineOptions{1, 4},
                   [&](std::size_t i) {
                     if (i == 20) throw std::runtime_error("item 20 is broken");
                     std::lock_guard<std::mutex> lock(mutex);
                     processed.insert(i);
                   },
                   [&](std::size_t i) {
                     SQLite::Statement insert(catalog_connection(catalog),
                                              "INSERT INTO done_items VALUES (?)");
                     insert.bind(1, static_cast<std::int64_t>(i));
                     insert.exec();
                   }),
               std::runtime_error);
  // Every item that was processed before the failure is in the catalog after it.
  SQLite::Statement count(catalog_connection(catalog), "SELECT count(*), max(i) FROM done_items");
  ASSERT_TRUE(count.executeStep());
  EXPECT_EQ(static_cast<std::size_t>(count.getColumn(0).getInt()), processed.size());
  EXPECT_GT(processed.size(), 0u);
  EXPECT_LT(count.getColumn(1).getInt(), 20);
}

TEST(RecordingPipeline, TheLastBatchIsToldItIsTheLastAlsoAfterAFailure) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  std::vector<bool> batches;
  std::size_t recorded = 0;
  run_recording_pipeline(
      catalog, 20, PipelineOptions{1, 7}, [](std::size_t) {}, [&](std::size_t) { ++recorded; },
      [&](bool last) { batches.push_back(last); });
  EXPECT_EQ(recorded, 20u);
  EXPECT_EQ(batches, (std::vector<bool>{false, false, true}));

  batches.clear();
  EXPECT_THROW(run_recording_pipeline(
                   catalog, 20, PipelineOptions{1, 5},
                   [](std::size_t i) {
                     if (i == 5) throw std::runtime_error("item 5 is broken");
                   },
                   [](std::size_t) {}, [&](bool last) { batches.push_back(last); }),
               std::runtime_error);
  ASSERT_FALSE(batches.empty());
  EXPECT_TRUE(batches.back()) << "the flush after the failure is the last";
  EXPECT_EQ(std::count(batches.begin(), batches.end(), true), 1);
}

TEST(RecordingPipeline, ARecordThatThrowsRollsBackItsTransaction) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  catalog_connection(catalog).exec("CREATE TABLE done_items (i INTEGER PRIMARY KEY)");
  EXPECT_THROW(run_recording_pipeline(
                   catalog, 10, PipelineOptions{1, 100}, [](std::size_t) {},
                   [&](std::size_t i) {
                     SQLite::Statement insert(catalog_connection(catalog),
                                              "INSERT INTO done_items VALUES (?)");
                     insert.bind(1, static_cast<std::int64_t>(i));
                     insert.exec();
                     if (i == 5) throw std::runtime_error("cannot record item 5");
                   }),
               std::runtime_error);
  // All ten items would share one transaction (commit every 100): none of it remains.
  EXPECT_EQ(catalog_connection(catalog).execAndGet("SELECT count(*) FROM done_items").getInt(), 0);
}

}  // namespace
}  // namespace rose::catalog
