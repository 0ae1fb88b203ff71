name: kitti2015
description: KITTI 2015 training set (200 pairs), clear and synthetic night, fog and rain, as the RoSe paper's Adverse-KITTI.
dataset: kitti2015
split: training
max_disp: 192
columns:
  - {label: clear, title: Clear}
  - {label: syn-fog, title: Foggy (synthetic)}
  - {label: syn-rain, title: Rainy (synthetic)}
  - {label: syn-night, title: Night (synthetic)}
