# Left/right exposure mismatch: the right view's linear light times 2^exposure_ev before the sRGB
# curve (+1 EV doubles it; past white it clips, as a saturated sensor does).
weather: rig-exposure
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: exposure_ev, label: "exposure mismatch (EV)"}
severities:
  1: {exposure_ev: 0.25}
  2: {exposure_ev: 0.5}
  3: {exposure_ev: 1}
  4: {exposure_ev: 1.5}
  5: {exposure_ev: 2}
ranges:
  exposure_ev: [-6, 6]
