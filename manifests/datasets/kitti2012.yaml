name: kitti2012
description: KITTI Stereo 2012 - 194 training and 195 test pairs, ~1226x370, lidar ground truth.
layout: |
  training/colored_0/%06d_10.png       left colour image
  training/colored_1/%06d_10.png       right colour image
  training/disp_occ/%06d_10.png        left disparity, all pixels (16-bit, value/256, 0 = invalid)
  training/disp_noc/%06d_10.png        left disparity without occluded pixels
  training/calib/%06d.txt              P0..P3; the colour pair is P2 / P3
  testing/                             images and calibration only
disparity_scale: 256
max_disparity: 192
splits: [training, testing]
weather: [clear]
