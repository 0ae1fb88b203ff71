#include "rose/translate/synthesis_pipeline.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "rose/catalog/dataset_indexer.h"
#include "rose/catalog/path_safety.h"
#include "rose/catalog/rendition_store.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/stereo_sample.h"
#include "rose/data/street_scene.h"
#include "rose/translate/rendition_report.h"
#include "rose/translate/translator.h"
#include "test_support.h"

namespace rose::translate {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

class SynthesisPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data::StreetSceneOptions options;
    // Large enough that rain's streaks and reflections leave some surface to score.
    options.width = 320;
    options.height = 96;
    options.frames = 3;
    data::write_street_scene_dataset(folder_ / "sample", options);
  }

  std::unique_ptr<catalog::Catalog> indexed(const std::string& name) {
    auto catalog = std::make_unique<catalog::Catalog>(folder_ / name);
    catalog::index_dataset(*catalog, *data::make_dataset_adapter("kitti2015"), folder_ / "sample");
    return catalog;
  }

  SynthesisOptions options(const std::string& out, int jobs = 2) {
    SynthesisOptions o;
    o.output_root = folder_ / out;
    o.weathers = {"fog", "rain", "night"};
    o.preset_folders = preset_folders(data::default_manifest_folder());
    o.jobs = jobs;
    o.seed = 5;
    return o;
  }

  // (sample, weather) -> left and right hashes.
  static std::map<std::pair<std::int64_t, std::string>, std::string> hashes(catalog::Catalog& c) {
    std::map<std::pair<std::int64_t, std::string>, std::string> result;
    for (const auto& r : catalog::RenditionStore(c).all())
      result[{r.sample_id, r.weather}] = std::string(catalog::rendition_status_name(r.status)) +
                                         ":" + r.left_hash + ":" + r.right_hash;
    return result;
  }

  TemporaryFolder folder_;
};

TEST_F(SynthesisPipelineTest, RendersEveryWeatherForEverySampleWithProvenance) {
  auto catalog = indexed("c.db");
  const SynthesisReport report = run_synthesis(*catalog, options("out"));
  EXPECT_EQ(report.items, 9u);
  EXPECT_EQ(report.done, 9u);
  EXPECT_EQ(report.failed, 0u);
  const auto rows = catalog::RenditionStore(*catalog).all();
  ASSERT_EQ(rows.size(), 9u);
  std::map<std::int64_t, catalog::CatalogSample> samples;
  for (auto& row : catalog->samples()) samples.emplace(row.sample.id, row);
  std::set<std::uint64_t> seeds;
  for (const auto& r : rows) {
    const catalog::CatalogSample& sample = samples.at(r.sample_id);
    EXPECT_EQ(r.translator, r.weather);
    EXPECT_EQ(r.translator_version, make_physics_translator(r.weather)->version());
    ASSERT_TRUE(r.pair_consistency) << r.weather;  // the pair as written, per-view effects in
    EXPECT_GT(*r.pair_consistency, 0.0);
    EXPECT_EQ(r.severity, 3);
    EXPECT_NE(r.parameters_json.find("\""), std::string::npos);
    seeds.insert(r.seed);
    EXPECT_TRUE(fs::exists(fs::path(r.output_root) / r.left_path));
    EXPECT_EQ(r.left_path, r.weather + "/" + catalog::dataset_folder("kitti2015", sample.root) +
                               "/" + sample.sample.files.left);
    ASSERT_TRUE(r.consistency);
    EXPECT_LE(*r.consistency, 2.0) << r.weather;
    // The view score, off-surface content and light judged too, is recorded beside it.
    ASSERT_TRUE(r.view_consistency) << r.weather;
    EXPECT_GT(*r.view_consistency, 0.5) << r.weather;
    EXPECT_LE(*r.view_consistency, 2.0) << r.weather;
  }
  EXPECT_EQ(seeds.size(), rows.size());  // each sample and weather draws its own randomness
  std::size_t checked = 0;
  EXPECT_TRUE(verify_renditions(*catalog, &checked).empty());
  EXPECT_EQ(checked, 18u);
  const SynthesisStatus status = synthesis_status(*catalog);
  EXPECT_EQ(status.samples, 3);
  ASSERT_EQ(status.folders.count("fog"), 1u);
  const FolderStatus& fog = status.folders.at("fog");
  EXPECT_EQ(fog.weather, "fog");
  EXPECT_EQ(fog.done, 3);
  EXPECT_EQ(fog.pending, 0);
  ASSERT_TRUE(fog.consistency_median);
  const nlohmann::json written = to_json(status);  // what `rose-synth status --json` prints
  EXPECT_EQ(written["samples"], 3);
  EXPECT_EQ(written["renditions"]["fog"]["done"], 3);
  EXPECT_EQ(written["renditions"]["fog"]["pending"], 0);
  EXPECT_DOUBLE_EQ(written["renditions"]["fog"]["consistency_median"].get<double>(),
                   *fog.consistency_median);
}

// The item seed is part of the reproducibility contract (the same seed gives the same bytes on
// every platform and in every catalog): its value for a fixed sample is pinned, so that a change
// to it is a decision, not an accident, and it changes with each of its inputs.
TEST(RenditionSeed, IsPinnedAndChangesWithEachOfItsInputs) {
  data::StereoSample sample;
  sample.dataset = "kitti2015";
  sample.split = "training";
  sample.frame = "000000_10";
  sample.files.left = "training/image_2/000000_10.png";
  sample.files.right = "training/image_3/000000_10.png";
  const std::uint64_t seed = rendition_seed(5, sample, "fog", 3);
  EXPECT_EQ(data::identity_hex(seed), "0f6cd3ec36700467");
  sample.id = 42;  // a catalog row id is no part of it
  EXPECT_EQ(rendition_seed(5, sample, "fog", 3), seed);
  EXPECT_NE(rendition_seed(6, sample, "fog", 3), seed);
  EXPECT_NE(rendition_seed(5, sample, "rain", 3), seed);
  EXPECT_NE(rendition_seed(5, sample, "fog", 4), seed);
  sample.frame = "000001_10";
  sample.files.left = "training/image_2/000001_10.png";
  EXPECT_NE(rendition_seed(5, sample, "fog", 3), seed);
}

TEST_F(SynthesisPipelineTest, IdenticalBytesWhateverTheNumberOfJobs) {
  auto one = indexed("one.db");
  auto two = indexed("two.db");
  run_synthesis(*one, options("out1", 1));
  run_synthesis(*two, options("out2", 2));
  EXPECT_EQ(hashes(*one), hashes(*two));
}

TEST_F(SynthesisPipelineTest, ResumesForcesAndRetriesFailures) {
  auto catalog = indexed("c.db");
  EXPECT_EQ(run_synthesis(*catalog, options("out")).done, 9u);
  const SynthesisReport again = run_synthesis(*catalog, options("out"));
  EXPECT_EQ(again.items, 0u);
  EXPECT_EQ(again.already_done, 9u);
  SynthesisOptions force = options("out");
  force.force = true;
  force.weathers = {"fog"};
  EXPECT_EQ(run_synthesis(*catalog, force).done, 3u);
  EXPECT_EQ(catalog::RenditionStore(*catalog).all().size(), 9u);  // replaced, not duplicated
}

TEST_F(SynthesisPipelineTest, AFailingItemIsRecordedAndTheRunGoesOn) {
  auto catalog = indexed("c.db");
  fs::remove(folder_ / "sample/training/image_3/000001_10.png");
  const SynthesisReport report = run_synthesis(*catalog, options("out"));
  EXPECT_EQ(report.done, 6u);
  EXPECT_EQ(report.failed, 3u);
  ASSERT_EQ(report.failures.size(), 3u);
  EXPECT_NE(report.failures[0].problem.find("000001_10.png"), std::string::npos)
      << report.failures[0].problem;
  EXPECT_EQ(synthesis_status(*catalog).folders.at("rain").failed, 1);
}

TEST_F(SynthesisPipelineTest, RejectsAboveTheInconsistencyLimit) {
  auto catalog = indexed("c.db");
  SynthesisOptions strict = options("out");
  strict.max_inconsistency = 1e-6;
  const SynthesisReport report = run_synthesis(*catalog, strict);
  EXPECT_EQ(report.rejected, 9u);
  EXPECT_EQ(synthesis_status(*catalog).folders.at("night").rejected, 3);
}

TEST_F(SynthesisPipelineTest, ShardsMergeIntoTheSameResultAsOneRun) {
  auto whole = indexed("whole.db");
  run_synthesis(*whole, options("out"));
  auto main = indexed("main.db");
  std::size_t items = 0;
  for (int shard = 0; shard < 2; ++shard) {
    const std::string name = "shard" + std::to_string(shard) + ".db";
    auto part = indexed(name);
    SynthesisOptions o = options("out_sharded");
    o.shard_index = shard;
    o.shard_count = 2;
    items += run_synthesis(*part, o).items;
    part.reset();
    catalog::RenditionStore(*main).merge_shard((folder_ / name).string());
  }
  EXPECT_EQ(items, 9u);
  EXPECT_EQ(hashes(*main), hashes(*whole));
}

}  // namespace
}  // namespace rose::translate
