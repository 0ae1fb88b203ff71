# Snow: flakes in 3-D drawn as discs in both cameras (rain's particle framework), scattering with
# beta = 2.996 / visibility and snow cover on the road; severity is the snowfall rate S (water
# equivalent), with the flake density, visibility and cover chosen to go with it.
weather: snow
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: snowfall_mm_h, label: "snowfall (mm/h of water)"}
camera: true                # photographed by the shared camera model (docs/weather.md)
parameters:
  exposure_s: 0.008           # motion blur = fall speed x exposure
  wind_m_s: 1.5
  near_m: 0.8                 # flakes are placed between these depths
  far_m: 15.0
  flake_opacity: 0.8          # opacity of a 1-px flake, before spreading along its blur
  camera_height_m: 1.65       # the road plane, for snow cover
severities:
  1: {snowfall_mm_h: 0.5, flakes_per_m3: 20, visibility_m: 2000, ground_cover: 0.05}
  2: {snowfall_mm_h: 1.0, flakes_per_m3: 40, visibility_m: 1000, ground_cover: 0.15}
  3: {snowfall_mm_h: 2.5, flakes_per_m3: 80, visibility_m: 500, ground_cover: 0.30}
  4: {snowfall_mm_h: 5.0, flakes_per_m3: 160, visibility_m: 250, ground_cover: 0.45}
  5: {snowfall_mm_h: 10.0, flakes_per_m3: 300, visibility_m: 120, ground_cover: 0.60}
ranges:                       # the parameters --set may change, and their valid values
  snowfall_mm_h: [0, 100]
  flakes_per_m3: [0, 5000]
  visibility_m: [1, 1000000]
  ground_cover: [0, 1]
  exposure_s: [0.0001, 0.1]
  wind_m_s: [-30, 30]
  near_m: [0.1, 1000]
  far_m: [0.2, 10000]
  flake_opacity: [0, 10]
  camera_height_m: [0.1, 10]
increasing: [[near_m, far_m]]
