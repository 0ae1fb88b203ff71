// What a listing selects of a catalog: samples by dataset, split, sequence and weather;
// renditions also by severity, split label, status, translator, depth source and consistency;
// the filters read from their option table as the command line and a file give them.

#include "rose/catalog/catalog_selection.h"

#include <gtest/gtest.h>

#include "rose/catalog/sample_json.h"
#include "rose/core/error.h"
#include "rose/data/rendition_name.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

using testing::TemporaryFolder;

class CatalogSelectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::int64_t dataset = catalog_.ensure_dataset("kitti2015", folder_ / "kitti");
    for (int i = 0; i < 3; ++i) {
      data::StereoSample sample = testing::kitti2015_sample("00000" + std::to_string(i) + "_10");
      sample.sequence = i < 2 ? "a" : "b";
      sample.split = i == 0 ? "testing" : "training";
      samples_.push_back(catalog_.upsert_sample(dataset, sample, static_cast<std::uint64_t>(i)));
    }
    RenditionStore store(catalog_);
    store.record(rendition(samples_[0], "fog", 5, "gt", 0.1, RenditionStatus::kDone));
    store.record(rendition(samples_[1], "fog", 3, "sgbm", 0.6, RenditionStatus::kRejected));
    store.record(rendition(samples_[2], "night", 3, "sgbm", std::nullopt, RenditionStatus::kDone));
  }

  static RenditionRecord rendition(std::int64_t sample, const std::string& weather, int severity,
                                   const std::string& depth, std::optional<double> consistency,
                                   RenditionStatus status) {
    const data::RenditionName name = data::preset_rendition_name(weather, severity, 3);
    RenditionRecord r;
    r.sample_id = sample;
    r.weather = weather;
    r.severity = severity;
    r.status = status;
    r.translator = "physics:" + weather;
    r.translator_version = "2";
    r.output_root = "/out";
    r.folder = name.folder;
    r.split_label = name.split_label;
    r.left_path = name.folder + "/l.png";
    r.right_path = name.folder + "/r.png";
    r.depth_source = depth;
    r.consistency = consistency;
    return r;
  }

  // The selection the given keys make, read through the table as --set or a file gives them.
  static CatalogSelection selection(const nlohmann::json& keys) {
    core::SettingsReader reader = core::file_settings_reader("selection.yaml", keys, "");
    CatalogSelection selected;
    catalog_selection_options().read(reader, selected);
    return selected;
  }

  std::vector<std::int64_t> rendition_samples(const nlohmann::json& keys) {
    std::vector<std::int64_t> ids;
    for (const ListedRendition& listed : select_renditions(catalog_, selection(keys)))
      ids.push_back(listed.sample.sample.id);
    return ids;
  }

  TemporaryFolder folder_;
  Catalog catalog_{folder_ / "c.db"};
  std::vector<std::int64_t> samples_;
};

TEST_F(CatalogSelectionTest, SamplesAreSelectedByWhereTheyComeFrom) {
  EXPECT_EQ(select_samples(catalog_, selection(nlohmann::json::object())).size(), 3u);
  EXPECT_EQ(select_samples(catalog_, selection({{"split", "training"}})).size(), 2u);
  EXPECT_EQ(select_samples(catalog_, selection({{"sequences", "b"}})).size(), 1u);
  EXPECT_EQ(select_samples(catalog_, selection({{"dataset", "ms2"}})).size(), 0u);
  EXPECT_EQ(select_samples(catalog_, selection({{"weather", "fog"}})).size(), 0u);
  EXPECT_EQ(select_samples(catalog_, selection({{"weather", "clear"}})).size(), 3u);
  // An empty text selects nothing out (`--dataset ""`), as no text does.
  EXPECT_EQ(select_samples(catalog_, selection({{"dataset", ""}, {"split", ""}})).size(), 3u);
  EXPECT_EQ(select_renditions(catalog_, selection({{"weather", ""}, {"translator", ""}})).size(),
            3u);
}

TEST_F(CatalogSelectionTest, RenditionsAreSelectedByHowTheyWereMadeToo) {
  using Ids = std::vector<std::int64_t>;
  EXPECT_EQ(rendition_samples(nlohmann::json::object()),
            (Ids{samples_[0], samples_[1], samples_[2]}));
  // weather is the rendition's, never the sample's (clear)
  EXPECT_EQ(rendition_samples({{"weather", "fog"}}), (Ids{samples_[0], samples_[1]}));
  EXPECT_EQ(rendition_samples({{"weather", "fog"}, {"split", "training"}}), (Ids{samples_[1]}));
  EXPECT_EQ(rendition_samples({{"severity", "3"}}), (Ids{samples_[1], samples_[2]}));
  EXPECT_EQ(rendition_samples({{"status", "rejected"}}), (Ids{samples_[1]}));
  EXPECT_EQ(rendition_samples({{"depth_source", "gt"}}), (Ids{samples_[0]}));
  EXPECT_EQ(rendition_samples({{"translator", "physics:night"}}), (Ids{samples_[2]}));
  EXPECT_EQ(
      rendition_samples({{"split_label", data::preset_rendition_name("fog", 5, 3).split_label}}),
      (Ids{samples_[0]}));
  // a rendition without a score is kept: nothing says it disagrees
  EXPECT_EQ(rendition_samples({{"max_inconsistency", "0.5"}}), (Ids{samples_[0], samples_[2]}));
}

TEST_F(CatalogSelectionTest, AListingOfSamplesKnowsWhichFiltersAreRenditionsOnly) {
  EXPECT_FALSE(rendition_filter_in(selection({{"dataset", "kitti2015"}, {"weather", "fog"}})));
  EXPECT_EQ(rendition_filter_in(selection({{"severity", "0"}})), "severity");
  EXPECT_EQ(rendition_filter_in(selection({{"max_inconsistency", "2"}})), "max_inconsistency");
}

TEST_F(CatalogSelectionTest, AFilterOutOfItsRangeIsRefusedByName) {
  for (const nlohmann::json& keys :
       {nlohmann::json{{"severity", "7"}}, nlohmann::json{{"status", "finished"}},
        nlohmann::json{{"max_inconsistency", "-1"}}}) {
    try {
      selection(keys);
      ADD_FAILURE() << keys.dump() << " was taken";
    } catch (const std::exception& error) {
      EXPECT_NE(std::string(error.what()).find(keys.begin().key()), std::string::npos)
          << error.what();
    }
  }
}

TEST_F(CatalogSelectionTest, EveryListedRenditionCarriesItsSample) {
  const std::vector<ListedRendition> listed =
      select_renditions(catalog_, selection({{"weather", "night"}}));
  ASSERT_EQ(listed.size(), 1u);
  const nlohmann::json json = to_json(listed[0]);
  EXPECT_EQ(json["sample_id"], samples_[2]);
  EXPECT_EQ(json["frame"], "000002_10");
  EXPECT_EQ(json["weather"], "night");
  EXPECT_TRUE(json["consistency"].is_null());
  EXPECT_EQ(json["depth_source"], "sgbm");
}

}  // namespace
}  // namespace rose::catalog
