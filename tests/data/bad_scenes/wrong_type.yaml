# Intentional error: text where a number belongs.
# expect: tests/data/bad_scenes/wrong_type.yaml:4: field 'simulation.duration_s': expected a finite number, got 'ten'
simulation:
  duration_s: ten
