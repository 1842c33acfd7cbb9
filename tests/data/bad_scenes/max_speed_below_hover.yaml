# Intentional error: these motors cannot lift 2 kg (hover needs sqrt(2 * 9.81 / (4 * 5.57e-6)) = 938 rad/s).
# expect: tests/data/bad_scenes/max_speed_below_hover.yaml:6: field 'airframe.max_speed_rad_s': 900 rad/s is below the hover speed 938.4
airframe:
  preset: quad_x
  mass_kg: 2.0
  max_speed_rad_s: 900
