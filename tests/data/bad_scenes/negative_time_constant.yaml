# Intentional error: a motor cannot respond before it is commanded.
# expect: tests/data/bad_scenes/negative_time_constant.yaml:4: field 'airframe.motor_time_constant_s': must be >= 0, got -0.005
airframe:
  motor_time_constant_s: -0.005
