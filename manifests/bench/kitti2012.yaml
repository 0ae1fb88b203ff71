name: kitti2012
description: KITTI 2012 training set (194 pairs), clear and synthetic night, fog and rain, as the RoSe paper's Adverse-KITTI.
dataset: kitti2012
split: training
max_disp: 192
columns:
  - {label: clear, title: Clear}
  - {label: syn-fog, title: Foggy (synthetic)}
  - {label: syn-rain, title: Rainy (synthetic)}
  - {label: syn-night, title: Night (synthetic)}
