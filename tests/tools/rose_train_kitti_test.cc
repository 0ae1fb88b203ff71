// The Adverse-KITTI recipes as a user runs them: KITTI 2012 and 2015 indexed into one catalog,
// frames of KITTI's size (1242x375) under the paper's 832x384 crop, renditions made from an
// estimated depth.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "rose_tool_commands.h"
#include "rose_train_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::recipe;
using testing::run_command;
using testing::synth;
using testing::train;

// The built-in sample (KITTI 2015's layout) laid out as KITTI 2012's training split: colored_0/1,
// disp_occ/noc and calib/ with P2 and P3 for the colour cameras.
void copy_as_kitti2012(const fs::path& kitti2015, const fs::path& kitti2012) {
  const fs::path from = kitti2015 / "training", to = kitti2012 / "training";
  for (const auto& [source, target] : {std::pair{"image_2", "colored_0"},
                                       {"image_3", "colored_1"},
                                       {"disp_occ_0", "disp_occ"},
                                       {"disp_noc_0", "disp_noc"}}) {
    fs::create_directories(to / target);
    for (const auto& entry : fs::directory_iterator(from / source))
      fs::copy_file(entry.path(), to / target / entry.path().filename());
  }
  fs::create_directories(to / "calib");
  for (const auto& entry : fs::directory_iterator(from / "calib_cam_to_cam")) {
    std::string text = testing::read_bytes(entry.path());
    text = std::regex_replace(text, std::regex("P_rect_0([23]):"), "P$1:");
    testing::write_text(to / "calib" / entry.path().filename(), text);
  }
}

TEST(RoseTrainKitti, TheKittiRecipesTrainOnBothDatasetsAtThePapersCrop) {
  testing::TemporaryFolder folder;
  const fs::path k15 = folder / "kitti2015", k12 = folder / "kitti2012";
  const std::string db = (folder / "kitti.db").string();
  ASSERT_EQ(
      run_command(synth("sample --out " + k15.string() + " --frames 2 --size 1242x375")).exit_code,
      0);
  copy_as_kitti2012(k15, k12);
  for (const auto& [dataset, root] : {std::pair{"kitti2015", k15}, {"kitti2012", k12}}) {
    const auto indexed = run_command(
        synth("index --quiet --db " + db + " --dataset " + dataset + " --root " + root.string()));
    ASSERT_EQ(indexed.exit_code, 0) << indexed.err;
  }
  const auto rendered =
      run_command(synth("run --quiet --db " + db + " --out " + (folder / "adverse").string() +
                        " --weather fog --depth sgbm"));
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;

  // Step 1, then the photometric baseline, of the paper's recipes with the small network: one
  // step each at the recipe's crop.
  const std::string small = " --set catalog=" + db + " --set weathers=fog --set network=small" +
                            " --set foundation=random --set batch_size=1 --set train_iterations=1" +
                            " --set steps=1 --set checkpoint_every=1 --set validate_every=0" +
                            " --set threads=2 --quiet";
  for (const char* name : {"kitti-self", "kitti-photometric"}) {
    const auto trained = run_command(
        train("run --manifest " + recipe(name) + small + " --out " + (folder / name).string()));
    ASSERT_EQ(trained.exit_code, 0) << name << "\n" << trained.err;
    EXPECT_NE(trained.err.find("crop 832x384: larger than the smallest images (1242 wide, 375 "
                               "high)"),
              std::string::npos)
        << trained.err;
    EXPECT_TRUE(fs::exists(folder / name / "last.ckpt")) << name;
  }
  // With no frame held out it draws the two samples of each dataset; the copies show the same
  // pixels, so they are two frames (the frame identity is what the image shows). What is drawn
  // does not depend on the crop, so this run's step is a small one.
  const auto all = run_command(train("run --manifest " + recipe("kitti-self") + small + " --out " +
                                     (folder / "all").string() +
                                     " --set validation_holdout=0 --set crop=128,64"));
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_NE(all.err.find("samples: 4 drawn from " + db), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("(2 distinct frames"), std::string::npos) << all.err;
}

}  // namespace
}  // namespace rose
