# Intentional error: no such controller type (the registry suggests the closest one).
# expect: tests/data/bad_scenes/unknown_controller.yaml:4: field 'controller.type': 'cascade_pdi' is not allowed; did you mean 'cascade_pid'?
controller:
  type: cascade_pdi
