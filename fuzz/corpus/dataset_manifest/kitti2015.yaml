name: kitti2015
description: KITTI Stereo 2015 - 200 training and 200 test pairs from a car, ~1242x375, lidar ground truth.
layout: |
  training/image_2/%06d_10.png         left colour image (the *_11 frames are the next time step)
  training/image_3/%06d_10.png         right colour image
  training/disp_occ_0/%06d_10.png      left disparity, all pixels with lidar (16-bit, value/256, 0 = invalid)
  training/disp_noc_0/%06d_10.png      left disparity without occluded pixels
  training/obj_map/%06d_10.png         8-bit, 0 = background, > 0 = foreground object (D1-fg / D1-bg)
  training/calib_cam_to_cam/%06d.txt   P_rect_02 / P_rect_03; baseline = (P2[3] - P3[3]) / fx (~0.54 m)
  testing/                             images and calibration only
disparity_scale: 256
max_disparity: 192
splits: [training, testing]
weather: [clear]
