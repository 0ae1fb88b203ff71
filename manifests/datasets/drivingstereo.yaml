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
