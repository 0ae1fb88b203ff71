name: drivingstereo
description: >-
  DrivingStereo weather validation set: the real sunny (clear), foggy and rainy subsets, and night
  synthesised from the test split (rose-synth run --split test --weather night), as in the RoSe
  paper's DrivingStereo table. No column takes a training frame. The cloudy subset is indexed
  too; add cloudy to splits and {label: cloudy, splits: [cloudy]} to score it.
dataset: drivingstereo
splits: [sunny, foggy, rainy, test]
# The paper's cap (128 for DrivingStereo and MS2) and the released evaluator's iterations and
# padding; the dataset's half-size images.
max_disp: 128
protocol:
  iterations: 24
  padding: 64
  resolution: half-size images (about 881x400)
columns:
  - {label: sunny, title: Clear, splits: [sunny]}
  - {label: foggy, title: Foggy, splits: [foggy]}
  - {label: rainy, title: Rainy, splits: [rainy]}
  - {label: syn-night, title: Night (synthetic), splits: [test]}
