name: drivingstereo
description: >-
  DrivingStereo weather validation set: the real sunny (clear), foggy and rainy subsets, and night
  synthesised from the sunny subset (rose-synth run --weather night --source-weather sunny), as in
  the RoSe paper's DrivingStereo table. The cloudy subset is indexed too; add {label: cloudy} to
  score it.
dataset: drivingstereo
max_disp: 192
columns:
  - {label: sunny, title: Clear}
  - {label: foggy, title: Foggy}
  - {label: rainy, title: Rainy}
  - {label: syn-night, title: Night (synthetic)}
