#include "rose/data/dataset_manifest.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "test_support.h"

namespace rose::data {
namespace {

TEST(DatasetManifest, EveryAdapterHasAManifestThatParses) {
  const auto folder = default_manifest_folder() / "datasets";
  for (const std::string& name : dataset_adapter_names()) {
    const DatasetManifest manifest = load_dataset_manifest(folder / (name + ".yaml"));
    EXPECT_EQ(manifest.name, name);
    EXPECT_FALSE(manifest.description.empty()) << name;
    EXPECT_FALSE(manifest.layout.empty()) << name;
    EXPECT_FALSE(manifest.splits.empty()) << name;
    EXPECT_GT(manifest.max_disparity, 0) << name;
  }
  EXPECT_EQ(load_dataset_manifest(folder / "drivingstereo.yaml").weather,
            (std::vector<std::string>{"clear", "sunny", "cloudy", "foggy", "rainy"}));
}

TEST(DatasetManifest, ErrorsNameTheFile) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "bad.yaml", "name: [unclosed\n");
  testing::write_text(folder / "nameless.yaml", "description: x\n");
  // Found by fuzz_dataset_manifest: a document that is a scalar, not a map.
  testing::write_text(folder / "scalar.yaml", "descr[training, ting\n");
  for (const char* file : {"bad.yaml", "nameless.yaml", "scalar.yaml", "absent.yaml"}) {
    try {
      load_dataset_manifest(folder / file);
      ADD_FAILURE() << file;
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), folder / file);
    }
  }
}

}  // namespace
}  // namespace rose::data
