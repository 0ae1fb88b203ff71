# A right lens out of focus: its light spread over a disc, the circle of confusion, of
# coc_diameter_px pixels in diameter (the same at every depth; 1 px or less is sharp).
weather: rig-defocus
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: coc_diameter_px, label: "defocus blur (px, circle of confusion)"}
severities:
  1: {coc_diameter_px: 1.5}
  2: {coc_diameter_px: 2.5}
  3: {coc_diameter_px: 4}
  4: {coc_diameter_px: 6}
  5: {coc_diameter_px: 9}
ranges:
  coc_diameter_px: [0, 64]
