// A dataset's files are known by where they lie, without a catalog: what keeps a tool from
// replacing a ground truth that reads just as its own output does.

#include "rose/data/dataset_layout.h"

#include <gtest/gtest.h>

#include "rose/data/disparity_io.h"
#include "rose/data/earlier_outputs.h"
#include "test_support.h"

namespace rose::data {
namespace {

namespace fs = std::filesystem;

// Ground truth wherever its layout puts it; images where the layout's other folders are beside
// them, since a dir: predictor's tree mirrors the left images' paths and is a user's own.
TEST(DatasetLayout, EachLayoutsFilesAreKnownByTheirFolders) {
  testing::TemporaryFolder folder;
  for (const char* made : {"kitti/testing/image_2", "kitti/testing/image_3", "sf/disparity",
                           "ds/train-disparity-map", "ms2/proj_depth"})
    fs::create_directories(folder / made);
  for (const auto& [path, dataset] : std::vector<std::pair<std::string, std::string>>{
           {"kitti/training/disp_occ_0/000000_10.png", "kitti2015"},
           {"kitti/testing/image_3/000000_10.png", "kitti2015"},
           {"k12/training/disp_noc/000000_10.png", "kitti2012"},
           {"sf/driving/disparity/15mm/forward/fast/left/0001.pfm", "sceneflow"},
           {"sf/frames_finalpass/TRAIN/A/0000/right/0006.png", "sceneflow"},
           {"ds/train-disparity-map/2018-07-09/a.png", "drivingstereo"},
           {"ds/train-left-image/2018-07-09/a.jpg", "drivingstereo"},
           {"ms2/proj_depth/seq/rgb/disp_filtered/0001.png", "ms2"},
           {"ms2/sync_data/seq/rgb/img_left/0001.png", "ms2"},
           {"vk/Scene01/fog/frames/depth/Camera_0/depth_00000.png", "vkitti2"},
           // A user's trees: predictions named after the left images, and folders of their own.
           {"preds/training/image_2/000000_10.pfm", ""},
           {"preds/frames_finalpass/TRAIN/A/0000/left/0006.pfm", ""},
           {"preds/train-left-image/2018-07-09/a.pfm", ""},
           {"preds/sync_data/seq/rgb/img_left/0001.pfm", ""},
           {"preds/Scene01/fog/frames/rgb/Camera_0/rgb_00000.pfm", ""},
           {"preds/training/000000_10.png", ""},
           {"preds/disp_occ_0/000000_10.png", ""},
           {"preds/left/0001.pfm", ""}})
    EXPECT_EQ(dataset_layout_of(folder / path), dataset) << path;
  // A Middlebury or ETH3D scene: its file names beside one another, not one name alone.
  testing::write_text(folder / "scene" / "im0.png", "");
  EXPECT_EQ(dataset_layout_of(folder / "scene" / "disp0GT.pfm"), "middlebury2014 or eth3d");
  EXPECT_EQ(dataset_layout_of(folder / "mine" / "disp0GT.pfm"), "");
}

TEST(DatasetLayout, AnEarlierMapOutsideADatasetIsReplaceableAndAGroundTruthIsNot) {
  testing::TemporaryFolder folder;
  const core::OutputKind kind = earlier_disparity_map();
  write_disparity(folder / "pred.png", testing::make_disparity(8, 6));
  write_disparity(folder / "kitti/training/disp_occ_0/000000_10.png",
                  testing::make_disparity(8, 6));
  testing::write_text(folder / "notes.pfm", "a user's notes");
  EXPECT_EQ(kind.difference(folder / "pred.png"), "");
  EXPECT_NE(kind.difference(folder / "kitti/training/disp_occ_0/000000_10.png").find("kitti2015"),
            std::string::npos);
  EXPECT_EQ(kind.difference(folder / "notes.pfm"), "no disparity map this toolkit reads");
}

}  // namespace
}  // namespace rose::data
