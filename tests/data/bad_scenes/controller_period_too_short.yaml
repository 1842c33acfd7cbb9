# Intentional error: the controller cannot run faster than the dynamics.
# expect: tests/data/bad_scenes/controller_period_too_short.yaml:5: field 'simulation.controller_period_s': 0.0005 s; allowed: a whole multiple
simulation:
  dynamics_step_s: 0.001
  controller_period_s: 0.0005
