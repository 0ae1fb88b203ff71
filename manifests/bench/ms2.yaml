name: ms2
description: >-
  MS2 (Multi-Spectral Stereo) RGB test sets: the real clear, rainy and night splits, and fog
  synthesised from the clear split, as in the RoSe paper's MS2 table.
dataset: ms2
max_disp: 192
columns:
  - {label: clear, title: Clear}
  - {label: syn-fog, title: Foggy (synthetic)}
  - {label: rainy, title: Rainy}
  - {label: night, title: Night}
