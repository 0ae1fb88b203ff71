# White-balance mismatch: the right camera's red/blue gain ratio off by white_balance_stops stops
# (red x 2^(s/2), blue x 2^(-s/2), green kept; positive: warmer), on linear light.
weather: rig-white-balance
default_severity: 3
# What a severity measures (the x axis of the robustness curves of rose-bench report):
axis: {parameter: white_balance_stops, label: "white-balance mismatch (stops, red against blue)"}
severities:
  1: {white_balance_stops: 0.1}
  2: {white_balance_stops: 0.25}
  3: {white_balance_stops: 0.5}
  4: {white_balance_stops: 0.75}
  5: {white_balance_stops: 1}
ranges:
  white_balance_stops: [-3, 3]
