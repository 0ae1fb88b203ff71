# A drifted rectification: the right view sits vertical_shift_px rows lower than the calibration
# says (negative: higher). The left view and its labels stay as they are (docs/rig.md).
weather: rig-vshift
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: vertical_shift_px, label: "vertical misalignment (px)"}
severities:
  1: {vertical_shift_px: 0.5}
  2: {vertical_shift_px: 1}
  3: {vertical_shift_px: 2}
  4: {vertical_shift_px: 3}
  5: {vertical_shift_px: 5}
ranges:                       # the parameters --set may change, and their valid values
  vertical_shift_px: [-50, 50]
