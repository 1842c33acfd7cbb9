# Intentional error: the same key twice (YAML would silently keep the first value).
# expect: tests/data/bad_scenes/duplicate_key.yaml:6: field 'airframe.mass_kg': appears twice (first on line 4)
airframe:
  mass_kg: 0.5
  preset: quad_x
  mass_kg: 0.7
