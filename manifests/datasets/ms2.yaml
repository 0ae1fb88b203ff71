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
# The official training sequences (train_list.txt) recorded by day in clear weather, which the
# paper keeps (its night and rainy training scenes are dropped): of the eight, 2021-08-06 after
# 17:00 is rain and 2021-08-13 after 21:00 night, as the official test lists of the same days show
# (test_rainy 08-06 16:45-16:59, test_night 08-13 21:18 and 22:16). The released code's
# train_day_list.txt holds these four and four more, two of them the test_day sequences.
# Recipes: sequences: clear_day_train.
sequence_lists:
  clear_day_train:
    - _2021-08-06-10-59-33
    - _2021-08-06-11-37-46
    - _2021-08-13-16-50-57
    - _2021-08-13-17-06-04
