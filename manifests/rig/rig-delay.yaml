# Frame desynchronisation: the right view taken delay_ms milliseconds after the left one while the
# car drives on (the built-in sample only, which renders any instant; at its 50 km/h, 10 ms is
# 0.14 m down the road). The labels are the left instant's.
weather: rig-delay
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: delay_ms, label: "right-view delay (ms)"}
severities:
  1: {delay_ms: 1}
  2: {delay_ms: 2}
  3: {delay_ms: 5}
  4: {delay_ms: 10}
  5: {delay_ms: 20}
ranges:
  delay_ms: [0, 200]
