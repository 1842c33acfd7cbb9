# Intentional error: a custom airframe with no rotors.
# expect: tests/data/bad_scenes/no_rotors.yaml:5: field 'airframe.rotors': needs at least 1 rotor
airframe:
  preset: custom
  rotors: []
