# Intentional error: mass must be positive.
# expect: tests/data/bad_scenes/mass_zero.yaml:5: field 'airframe.mass_kg': must be > 0 kg, got 0
airframe:
  preset: quad_x
  mass_kg: 0
