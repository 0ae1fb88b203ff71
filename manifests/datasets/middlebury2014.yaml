name: middlebury2014
description: Middlebury 2014 stereo (and MiddEval3) - high-resolution indoor scenes with dense structured-light ground truth.
layout: |
  <split>/<scene>/im0.png, im1.png     left and right image
  <split>/<scene>/disp0.pfm or disp0GT.pfm, disp1.pfm or disp1GT.pfm   float32, +inf = unknown
  <split>/<scene>/mask0nocc.png        255 = not occluded
  <split>/<scene>/calib.txt            cam0, cam1, doffs, baseline (mm); depth = baseline f / (d + doffs)
  the split is the parent folder (trainingQ, testF, ...); scenes directly under the root get
  "training" (with ground truth) or "test"
disparity_scale: 256
max_disparity: 400
splits: [training, test, trainingQ, trainingH, trainingF, testQ, testH, testF]
weather: [clear]
