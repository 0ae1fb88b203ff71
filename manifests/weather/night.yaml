# Night: exposure drop in linear light, street-light white balance, lamps and headlights in 3-D,
# lamp halos, Poisson-Gaussian noise per camera (variance = shot x + read).
weather: night
default_severity: 3
parameters:
  sky_darkness: 0.3
  sodium_fraction: 0.6        # 1 = all sodium lamps, 0 = all white LED
  lamp_spacing_m: 25
  lamp_offset_m: 7.5          # lamps stand this far either side of the camera
  lamp_height_m: 6.0          # above the road
  lamp_intensity: 4
  headlight_intensity: 6
  glow_intensity: 0.8
  glow_radius_m: 0.6
  camera_height_m: 1.65
severities:
  1: {darkness: 0.25, shot_noise: 0.0001}
  2: {darkness: 0.12, shot_noise: 0.0003}
  3: {darkness: 0.06, shot_noise: 0.0008}
  4: {darkness: 0.03, shot_noise: 0.003}
  5: {darkness: 0.015, shot_noise: 0.012}
ranges:                       # the parameters --set may change, and their valid values
  darkness: [0.001, 1]
  shot_noise: [0, 1]
  sky_darkness: [0, 1]
  sodium_fraction: [0, 1]
  lamp_spacing_m: [1, 1000]
  lamp_offset_m: [0, 100]
  lamp_height_m: [0.5, 50]
  lamp_intensity: [0, 1000]
  headlight_intensity: [0, 1000]
  glow_intensity: [0, 100]
  glow_radius_m: [0, 10]
  camera_height_m: [0.1, 10]
