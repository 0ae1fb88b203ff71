#include "rose/catalog/dataset_indexer.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>

#include "rose/catalog/indexed_sample.h"
#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/sample_inspection.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

using testing::TemporaryFolder;
namespace fs = std::filesystem;

class DatasetIndexerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i < 4; ++i) testing::write_kitti2015_frame(root_.path(), "training", i);
  }

  IndexReport index(Catalog& catalog, std::int64_t run_id = 0) {
    IndexOptions options;
    options.batch_size = 2;  // several transactions even on a tiny tree
    options.run_id = run_id;
    return index_dataset(catalog, *adapter_, root_.path(), options);
  }

  // Makes the file look modified, whatever the file system's timestamp resolution.
  static void touch(const fs::path& path) {
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(5));
  }

  const data::ScanProblem* problem_for(const IndexReport& report, const std::string& fragment) {
    const auto it = std::find_if(
        report.skipped.begin(), report.skipped.end(),
        [&](const data::ScanProblem& p) { return p.path.find(fragment) != std::string::npos; });
    return it == report.skipped.end() ? nullptr : &*it;
  }

  TemporaryFolder root_;
  TemporaryFolder work_;
  std::unique_ptr<data::DatasetAdapter> adapter_ = data::make_dataset_adapter("kitti2015");
};

TEST_F(DatasetIndexerTest, ReindexingIsIdempotent) {
  Catalog catalog(work_ / "c.db");
  const IndexReport first = index(catalog);
  EXPECT_EQ(first.scanned, 4u);
  EXPECT_EQ(first.added, 4u);
  EXPECT_TRUE(first.skipped.empty());
  const auto before = catalog.samples();
  const IndexReport second = index(catalog);
  EXPECT_EQ(second.added, 0u);
  EXPECT_EQ(second.updated, 0u);
  EXPECT_EQ(second.unchanged, 4u);
  EXPECT_EQ(catalog.sample_count(), 4);
  const auto after = catalog.samples();
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].sample.id, before[i].sample.id);
    EXPECT_EQ(after[i].revision, 1);
  }
  EXPECT_EQ(before[0].sample.width, 8);
  EXPECT_EQ(before[0].sample.height, 6);
  EXPECT_NEAR(before[0].sample.calibration.baseline_m, 0.5327, 1e-4);
}

TEST_F(DatasetIndexerTest, DetectsAChangedFileAndKeepsTheId) {
  Catalog catalog(work_ / "c.db");
  index(catalog);
  const auto id = catalog.samples()[1].sample.id;
  touch(root_ / "training/calib_cam_to_cam/000001.txt");
  const IndexReport report = index(catalog);
  EXPECT_EQ(report.updated, 1u);
  EXPECT_EQ(report.unchanged, 3u);
  const auto rows = catalog.samples();
  EXPECT_EQ(rows[1].sample.id, id);
  EXPECT_EQ(rows[1].revision, 2);
}

// Each sample's frame identity (what its left image shows) is recorded at indexing; one a catalog
// does not hold yet (indexed before schema 14) is filled in by the next index, nothing else
// changed.
TEST_F(DatasetIndexerTest, RecordsWhatEachLeftImageShows) {
  Catalog catalog(work_ / "c.db");
  index(catalog);
  std::vector<CatalogSample> rows = catalog.samples();
  for (const CatalogSample& row : rows)
    EXPECT_EQ(row.frame_identity, data::frame_identity(row.root, row.sample))
        << row.sample.files.left;
  {
    SQLite::Database database((work_ / "c.db").string(), SQLite::OPEN_READWRITE);
    database.exec("UPDATE samples SET frame_identity = NULL");
  }
  EXPECT_EQ(catalog.samples()[2].frame_identity, 0u);
  EXPECT_EQ(frame_identity(catalog.samples()[2]), rows[2].frame_identity);  // computed meanwhile
  const IndexReport again = index(catalog);
  EXPECT_EQ(again.unchanged, 4u);
  EXPECT_EQ(again.updated, 0u);
  for (const CatalogSample& row : catalog.samples()) {
    EXPECT_EQ(row.frame_identity, data::frame_identity(row.root, row.sample));
    EXPECT_EQ(row.revision, 1);
  }
}

// A ground-truth file of the layout that is a FIFO or a folder is reported by name, never taken
// for a sample without ground truth (and the FIFO is never opened: the index does not block).
TEST_F(DatasetIndexerTest, AGroundTruthThatIsAFifoOrAFolderIsReportedNotIgnored) {
  const fs::path fifo = root_ / "training/disp_occ_0/000001_10.png";
  const fs::path folder = root_ / "training/disp_occ_0/000002_10.png";
  fs::remove(fifo);
  fs::remove(folder);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(folder);
  Catalog catalog(work_ / "c.db");
  const IndexReport report = index(catalog);
  EXPECT_EQ(report.added, 2u);
  ASSERT_EQ(report.skipped.size(), 2u);
  for (const fs::path& bad : {fifo, folder}) {
    const data::ScanProblem* problem = problem_for(report, bad.filename().string());
    ASSERT_NE(problem, nullptr) << bad;
    EXPECT_EQ(problem->path, bad.string());
    EXPECT_NE(problem->problem.find("not a regular file"), std::string::npos) << problem->problem;
  }
  for (const CatalogSample& row : catalog.samples()) EXPECT_TRUE(row.sample.files.disparity);
}

TEST_F(DatasetIndexerTest, RemovesSamplesThatVanished) {
  Catalog catalog(work_ / "c.db");
  index(catalog);
  fs::remove(root_ / "training/image_2/000003_10.png");
  const IndexReport report = index(catalog);
  EXPECT_EQ(report.removed, 1u);
  EXPECT_EQ(catalog.sample_count(), 3);
}

TEST_F(DatasetIndexerTest, SkipsBadSamplesWithReasonsAndKeepsTheGoodOnes) {
  fs::remove(root_ / "training/image_3/000000_10.png");
  testing::write_bytes(root_ / "training/image_2/000001_10.png",
                       std::string("\x89PNG\r\n\x1a\n", 8));
  testing::write_disparity_file(root_ / "training/disp_occ_0/000002_10.png", 9, 6);
  testing::write_text(root_ / "training/calib_cam_to_cam/000003.txt", "P_rect_02: 1 2 3\n");
  testing::write_kitti2015_frame(root_.path(), "training", 4);

  Catalog catalog(work_ / "c.db");
  const auto run = catalog.begin_run("test", "test", "{}");
  const IndexReport report = index(catalog, run);
  EXPECT_EQ(report.added, 1u);
  ASSERT_EQ(report.skipped.size(), 4u);

  const data::ScanProblem* missing = problem_for(report, "image_3/000000_10.png");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->problem, "missing right image (file does not exist)");
  const data::ScanProblem* truncated = problem_for(report, "image_2/000001_10.png");
  ASSERT_TRUE(truncated);
  EXPECT_NE(truncated->problem.find("truncated"), std::string::npos) << truncated->problem;
  const data::ScanProblem* size = problem_for(report, "disp_occ_0/000002_10.png");
  ASSERT_TRUE(size);
  EXPECT_NE(size->problem.find("disparity map is 9x6 but the left image"), std::string::npos)
      << size->problem;
  const data::ScanProblem* calibration = problem_for(report, "calib_cam_to_cam/000003.txt");
  ASSERT_TRUE(calibration);
  EXPECT_NE(calibration->problem.find("malformed calibration"), std::string::npos);

  EXPECT_EQ(catalog.run_problems(run).size(), 4u);
  EXPECT_EQ(catalog.sample_count(), 1);
}

TEST_F(DatasetIndexerTest, ASampleThatWentBadIsKeptAsItWasAndReported) {
  Catalog catalog(work_ / "c.db");
  index(catalog);
  const auto before = catalog.samples();
  testing::write_disparity_file(root_ / "training/disp_noc_0/000002_10.png", 8, 7);
  touch(root_ / "training/disp_noc_0/000002_10.png");
  const IndexReport report = index(catalog);
  EXPECT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.kept, 1u);
  EXPECT_EQ(report.removed, 0u);
  ASSERT_EQ(catalog.sample_count(), 4);
  const auto after = catalog.samples();
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].fingerprint, before[i].fingerprint);  // nothing downgraded
    EXPECT_EQ(after[i].revision, before[i].revision);
  }
}

TEST_F(DatasetIndexerTest, AnUnreadableFolderChangesNothing) {
  if (!testing::enforce_file_permissions()) GTEST_SKIP() << "file permissions are not enforced";
  Catalog catalog(work_ / "c.db");
  index(catalog);
  const fs::path ground_truth = root_ / "training/disp_occ_0";
  fs::permissions(ground_truth, fs::perms::none);
  const IndexReport report = index(catalog);
  fs::permissions(ground_truth, fs::perms::owner_all);
  EXPECT_TRUE(report.incomplete);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].problem.find("cannot read this folder"), std::string::npos);
  EXPECT_EQ(catalog.sample_count(), 4);
  for (const auto& row : catalog.samples()) EXPECT_TRUE(row.sample.files.disparity);
}

TEST_F(DatasetIndexerTest, SplitFilterTouchesOnlyThatSplit) {
  testing::write_kitti2015_frame(root_.path(), "testing", 0, false);
  Catalog catalog(work_ / "c.db");
  IndexOptions options;
  options.split = "testing";
  EXPECT_EQ(index_dataset(catalog, *adapter_, root_.path(), options).added, 1u);
  EXPECT_EQ(index(catalog).added, 4u);  // training added, testing unchanged
  options.split = "training";
  EXPECT_EQ(index_dataset(catalog, *adapter_, root_.path(), options).removed, 0u);
  EXPECT_EQ(catalog.sample_count(), 5);
}

TEST_F(DatasetIndexerTest, BadRootsAreFatal) {
  Catalog catalog(work_ / "c.db");
  EXPECT_THROW(index_dataset(catalog, *adapter_, work_ / "absent"), core::FileError);
  EXPECT_THROW(index_dataset(catalog, *data::make_dataset_adapter("kitti2012"), root_.path()),
               core::FileError);
  IndexOptions options;
  options.split = "nonexistent";
  try {
    index_dataset(catalog, *adapter_, root_.path(), options);
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_NE(error.problem().find("no kitti2015 samples found in split 'nonexistent'"),
              std::string::npos);
  }
}

TEST(DatasetRegistry, KnowsEveryAdapterAndRejectsOthers) {
  EXPECT_EQ(data::dataset_adapter_names(),
            (std::vector<std::string>{"drivingstereo", "eth3d", "kitti2012", "kitti2015",
                                      "middlebury2014", "ms2", "sceneflow", "vkitti2"}));
  for (const std::string& name : data::dataset_adapter_names())
    EXPECT_EQ(data::make_dataset_adapter(name)->name(), name);
  try {
    data::make_dataset_adapter("kitti2016");
    FAIL();
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown dataset 'kitti2016'"), std::string::npos);
  }
}

}  // namespace
}  // namespace rose::catalog
