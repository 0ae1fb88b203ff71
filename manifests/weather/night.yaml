# Night: the daylight scaled down in linear light, street-light white balance, lamps (shining
# down) and headlights in 3-D, lamp halos and glare, then the shared camera model, whose
# auto-exposure runs out of exposure and gain (noise, motion blur). Severity: less light.
weather: night
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: darkness, label: "ambient light (fraction of daylight)"}
camera: true                # photographed by the shared camera model (docs/weather.md)
parameters:
  sky_darkness: 0.3
  sodium_fraction: 0.6        # 1 = all sodium lamps, 0 = all white LED
  lamp_spacing_m: 25
  lamp_offset_m: 7.5          # lamps stand this far either side of the camera
  lamp_height_m: 6.0          # above the road
  headlight_intensity: 6
  glow_intensity: 0.8
  glow_radius_m: 0.6
  bloom_intensity: 0.3          # light above full scale spreads into a halo this strong ...
  bloom_radius_px: 12           # ... and this wide (sigma)
  camera_height_m: 1.65
  camera_speed_m_s: 8           # the car drives; the longer night exposure blurs
severities:
  1: {darkness: 0.02, lamp_intensity: 6}       # dusk, a well-lit street
  2: {darkness: 0.008, lamp_intensity: 5}
  3: {darkness: 0.003, lamp_intensity: 4}
  4: {darkness: 0.0015, lamp_intensity: 2.5}
  5: {darkness: 0.0007, lamp_intensity: 1.2}    # a dimly lit road
ranges:                       # the parameters --set may change, and their valid values
  darkness: [0.00001, 1]
  bloom_intensity: [0, 100]
  bloom_radius_px: [0, 200]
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
