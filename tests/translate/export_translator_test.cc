// scripts/export_cyclegan_turbo.py's export, on a small stand-in network made with Debian's
// python3-torch (export_translator_stand_in.py): the file it writes loads in this LibTorch and
// translates, and what LibTorch could not run is refused before anything is written.

#include <gtest/gtest.h>

#include "rose/translate/torchscript_translator.h"
#include "test_support.h"

namespace rose::translate {
namespace {

namespace fs = std::filesystem;

TEST(ExportTranslator, AStandInNetworksExportLoadsAndTranslatesHere) {
  if (!testing::python_torch_available())
    GTEST_SKIP() << "python3-torch is not installed (scripts/setup installs it)";
  testing::TemporaryFolder folder;
  const fs::path file = folder.path() / "stand_in.pt";
  const fs::path source = ROSE_SOURCE_DIR;
  const testing::CommandResult exported = testing::run_command(
      "/usr/bin/python3 " + (source / "tests/translate/export_translator_stand_in.py").string() +
      " " + (source / "scripts").string() + " " + file.string());
  ASSERT_EQ(exported.exit_code, 0) << exported.out << exported.err;
  // Each refusal names its reason; the script exits non-zero on any that does not come.
  EXPECT_NE(exported.out.find("stand-in export checks passed"), std::string::npos) << exported.out;
  EXPECT_NE(exported.out.find("differs from the eager network"), std::string::npos);

  const LoadedTranslator loaded = load_torchscript_translator(file, {}, nullptr);
  EXPECT_EQ(loaded.name, "stand-in");
  EXPECT_EQ(loaded.weather, "night");
  StereoScene scene;
  scene.left = testing::make_rgb_image(61, 29, 1);  // padded to 64 x 32, cropped back
  scene.right = testing::make_rgb_image(61, 29, 2);
  const TranslatedPair pair = loaded.translator->translate(scene, {}, 3);
  ASSERT_EQ(pair.left.size(), scene.left.size());
  ASSERT_EQ(pair.right.size(), scene.right.size());
  ASSERT_EQ(pair.left.type(), CV_8UC3);
  EXPECT_GT(cv::norm(pair.left, scene.left, cv::NORM_L1), 0.0);  // the network changed it
  const TranslatedPair again = loaded.translator->translate(scene, {}, 3);
  EXPECT_EQ(cv::norm(again.left, pair.left, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rose::translate
