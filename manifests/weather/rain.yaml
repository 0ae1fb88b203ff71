# Rain: drops in 3-D rendered as motion-blurred streaks in both cameras, rain extinction
# beta = 0.312 R^0.67 per km and wet-surface darkening; severity is the rain rate R.
weather: rain
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: rain_rate_mm_h, label: "rain rate (mm/h)"}
camera: true                # photographed by the shared camera model (docs/weather.md)
parameters:
  density_coefficient: 0.5    # visible drops per m^3 = coefficient * R^0.67
  exposure_s: 0.008           # streak length = fall speed x exposure
  wind_m_s: 1.0
  near_m: 1.0                 # drops are placed between these depths
  far_m: 20.0
  streak_opacity: 2.0          # per-pixel opacity of a 1-px-wide streak, before spreading
  camera_height_m: 1.65       # the road plane, for wet-road darkening and reflections
  ripple_m: 0.05              # ripples move a mirrored point up or down by this much ...
  ripple_scale_m: 0.8         # ... over patches this size on the road
  lens_drop_radius: 0.03      # mean drop radius on the lens, as a fraction of the image height
  lens_drop_blur_px: 3        # the drops are this far out of focus (Gaussian sigma)
severities:
  1: {rain_rate_mm_h: 5, wetness: 0.10, road_reflectance: 0.1, lens_drops: 2}
  2: {rain_rate_mm_h: 15, wetness: 0.15, road_reflectance: 0.2, lens_drops: 5}
  3: {rain_rate_mm_h: 30, wetness: 0.22, road_reflectance: 0.7, lens_drops: 26}
  4: {rain_rate_mm_h: 60, wetness: 0.28, road_reflectance: 0.75, lens_drops: 32}
  5: {rain_rate_mm_h: 100, wetness: 0.35, road_reflectance: 0.85, lens_drops: 40}
ranges:                       # the parameters --set may change, and their valid values
  rain_rate_mm_h: [0, 500]
  wetness: [0, 1]
  density_coefficient: [0, 100]
  exposure_s: [0.0001, 0.1]
  wind_m_s: [-30, 30]
  near_m: [0.1, 1000]
  far_m: [0.2, 10000]
  streak_opacity: [0, 100]
  camera_height_m: [0.1, 10]
  road_reflectance: [0, 1]
  ripple_m: [0, 1]
  ripple_scale_m: [0.01, 100]
  lens_drops: [0, 10000]
  lens_drop_radius: [0.001, 0.5]
  lens_drop_blur_px: [0, 50]
increasing: [[near_m, far_m]]
