# A right camera rolled about its optical axis: its view turns by rotation_deg about its principal
# point (positive: counter-clockwise as displayed). Users report networks breaking at 1-2 degrees.
weather: rig-rotation
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: rotation_deg, label: "rotation of the right view (degrees)"}
severities:
  1: {rotation_deg: 0.1}
  2: {rotation_deg: 0.25}
  3: {rotation_deg: 0.5}
  4: {rotation_deg: 1}
  5: {rotation_deg: 2}
ranges:
  rotation_deg: [-10, 10]
