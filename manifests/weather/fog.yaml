# Koschmieder fog: visibility (meteorological optical range) per severity; beta = 2.996 / V.
weather: fog
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: visibility_m, label: "visibility (m)"}
camera: true                # photographed by the shared camera model (docs/weather.md)
parameters:
  heterogeneity: 0.3          # relative variation of beta, smooth noise defined in 3-D
  heterogeneity_scale_m: 40   # size of the fog's patches
  guided_radius: 20           # transmission refinement: a 41-px guided filter window ...
  guided_eps: 0.001           # ... with this regulariser
severities:
  1: {visibility_m: 300}
  2: {visibility_m: 150}
  3: {visibility_m: 80}
  4: {visibility_m: 50}
  5: {visibility_m: 30}
ranges:                       # the parameters --set may change, and their valid values
  visibility_m: [1, 1000000]
  heterogeneity: [0, 1]
  heterogeneity_scale_m: [0.1, 10000]
  guided_radius: [0, 200]
  guided_eps: [0.0000001, 1]
