name: sample
description: The built-in procedural street scene (KITTI 2015 layout), clear and its synthetic night, fog and rain renditions.
dataset: kitti2015
split: training
max_disp: 192
columns:
  - {label: clear, title: Clear}
  - {label: syn-fog, title: Foggy (synthetic)}
  - {label: syn-rain, title: Rainy (synthetic)}
  - {label: syn-night, title: Night (synthetic)}
