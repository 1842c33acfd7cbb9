# Intentional error: no such preset.
# expect: tests/data/bad_scenes/unknown_preset.yaml:4: field 'airframe.preset': 'hexa_z' is not allowed; did you mean 'hexa_x'?
airframe:
  preset: hexa_z
