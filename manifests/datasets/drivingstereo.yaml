name: drivingstereo
description: DrivingStereo - 174,437 training and 7,751 test pairs at half size (~881x400), plus 500-frame sunny, cloudy, foggy and rainy subsets.
layout: |
  train-left-image/<seq>/<seq>_<time>.jpg, train-right-image/..., train-disparity-map/....png,
  train-depth-map/....png (depth in metres x 256)
  test-left-image/left-image-half-size/<seq>/..., test-right-image/right-image-half-size/...,
  test-disparity-map/disparity-map-half-size/...
  <sunny|cloudy|foggy|rainy>/.../left-image-half-size/ (and right-image-, disparity-map-)
  folders are found by name anywhere below the root; a "full-size" folder holds value/128 disparity
  calibration: <seq>.txt in any folder whose name contains "calib" (KITTI-style P_rect_101 /
  P_rect_103, T_103)
disparity_scale: 256
max_disparity: 192
splits: [train, test, sunny, cloudy, foggy, rainy]
weather: [clear, sunny, cloudy, foggy, rainy]
# The training sequences recorded in good visibility, as the RoSe authors list them
# (filelists/drivingstereo/train_list.txt of the released code): the paper trains on these alone,
# 84,665 pairs (rain and fog break the photometric assumption). Recipes: sequences: good_visibility.
sequence_lists:
  good_visibility:
    - 2018-07-09-16-11-56
    - 2018-07-16-15-37-46
    - 2018-07-18-11-25-02
    - 2018-07-24-14-31-18
    - 2018-07-27-11-39-31
    - 2018-08-13-17-45-03
    - 2018-08-17-09-45-58
    - 2018-10-10-07-51-49
    - 2018-10-11-17-08-31
    - 2018-10-12-07-57-23
    - 2018-10-15-11-43-36
    - 2018-10-16-11-13-47
    - 2018-10-17-15-38-01
    - 2018-10-18-15-04-21
    - 2018-10-19-09-30-39
    - 2018-10-22-10-44-02
    - 2018-10-23-15-06-54
    - 2018-10-24-11-01-00
    - 2018-10-31-06-55-01
