# Intentional error: a rotor thrust axis of length zero.
# expect: tests/data/bad_scenes/zero_axis.yaml:9: field 'airframe.rotors[3].axis': must not be zero
airframe:
  preset: custom
  rotors:
    - {position_m: [0.17, 0, 0], spin: ccw}
    - {position_m: [0, 0.17, 0], spin: cw}
    - {position_m: [-0.17, 0, 0], spin: ccw}
    - {position_m: [0, -0.17, 0], spin: cw, axis: [0, 0, 0]}
