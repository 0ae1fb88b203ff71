# The clear pair through the same pipeline, unchanged: the codec floor, and a test aid.
weather: identity
default_severity: 3
parameters: {}
