weather: fog
severities:
  x: {a: b}
