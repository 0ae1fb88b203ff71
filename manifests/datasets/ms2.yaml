name: ms2
description: MS2 (KAIST multi-spectral stereo) - the RGB pair, ~1224x384, day, night and rain sequences with filtered lidar depth.
layout: |
  sync_data/<seq>/rgb/img_left/*.png, sync_data/<seq>/rgb/img_right/*.png
  sync_data/<seq>/calib.npy            pickled dict: K_rgbL (3x3), T_rgbR (millimetres)
  proj_depth/<seq>/rgb/disp_filtered/*.png    disparity x 256 where present, else
  proj_depth/<seq>/rgb/depth_filtered/*.png   depth in metres x 256 (disparity = fx B / depth)
  <split>_list.txt                     one sequence per line: train, val, test_day, test_night, test_rainy
disparity_scale: 256
max_disparity: 192
splits: [train, val, test_day, test_night, test_rainy]
weather: [clear, night, rainy]
