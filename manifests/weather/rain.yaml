# Rain: drops in 3-D rendered as motion-blurred streaks in both cameras, rain extinction
# beta = 0.312 R^0.67 per km and wet-surface darkening; severity is the rain rate R.
weather: rain
default_severity: 3
parameters:
  density_coefficient: 0.5    # visible drops per m^3 = coefficient * R^0.67
  exposure_s: 0.008           # streak length = fall speed x exposure
  wind_m_s: 1.0
  near_m: 1.0                 # drops are placed between these depths
  far_m: 20.0
  streak_opacity: 2.0          # per-pixel opacity of a 1-px-wide streak, before spreading
  camera_height_m: 1.65       # the road plane, for wet-road darkening
severities:
  1: {rain_rate_mm_h: 5, wetness: 0.10}
  2: {rain_rate_mm_h: 15, wetness: 0.15}
  3: {rain_rate_mm_h: 30, wetness: 0.22}
  4: {rain_rate_mm_h: 60, wetness: 0.28}
  5: {rain_rate_mm_h: 100, wetness: 0.35}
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
increasing: [[near_m, far_m]]
