# Intentional error: minimum rotor speed above the maximum.
# expect: tests/data/bad_scenes/min_above_max.yaml:4: field 'airframe.min_speed_rad_s': (1600 rad/s) is above max_speed_rad_s (1500 rad/s)
airframe:
  min_speed_rad_s: 1600
  max_speed_rad_s: 1500
