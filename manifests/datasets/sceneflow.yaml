name: sceneflow
description: SceneFlow (FlyingThings3D, Monkaa, Driving) - rendered 960x540 pairs with exact dense disparity; the supervised pre-training set.
layout: |
  <subset>/frames_finalpass/<path>/left/NNNN.png, .../right/NNNN.png   (frames_cleanpass where a
  subset has no final pass)
  <subset>/disparity/<path>/left/NNNN.pfm, .../right/NNNN.pfm         float32; read as |d|
  the split is TRAIN / TEST from the path, "train" elsewhere
  rig: fx = fy = 1050 px (450 px for Driving 15 mm), principal point (479.5, 269.5), baseline 1
disparity_scale: 256
max_disparity: 192
splits: [train, test]
weather: [clear]
