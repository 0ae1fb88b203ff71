name: ms2
description: >-
  MS2 (Multi-Spectral Stereo) RGB test sets: the real clear (test_day), rainy and night splits,
  and fog synthesised from the clear test split (rose-synth run --split test_day --weather fog),
  as in the RoSe paper's MS2 table. No column takes a train or val frame.
dataset: ms2
splits: [test_day, test_rainy, test_night]
# The paper's cap and the released evaluator's iterations and padding, at the RGB pair's size.
max_disp: 128
protocol:
  iterations: 24
  padding: 64
  resolution: RGB images as recorded (about 1224x384)
columns:
  - {label: clear, title: Clear, splits: [test_day]}
  - {label: syn-fog, title: Foggy (synthetic), splits: [test_day]}
  - {label: rainy, title: Rainy, splits: [test_rainy]}
  - {label: night, title: Night, splits: [test_night]}
