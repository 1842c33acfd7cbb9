# Preset airframe quad_x (4 rotors): the default Hummingbird motors, propellers, mass and inertia
# (see scenes/default.yaml for every key and where the values come from), arranged as quad_x.
# Motor numbering and spin directions: docs/models/dynamics.md "Airframes". Classroom-style step waypoints,
# 4 s apart (the last one held 8 s) so the cascade PID settles on each one; tests check it gets
# within 0.1 m of every waypoint.
airframe:
  preset: quad_x
controller:
  type: cascade_pid      # default gains
reference:
  interpolation: step
  waypoints:
    - {t: 0,  position: [0.0, 0.0, 1.0], yaw_deg: 0}
    - {t: 4,  position: [1.0, 0.0, 1.5]}
    - {t: 8,  position: [1.0, 1.0, 1.5], yaw_deg: 90}
    - {t: 12, position: [0.0, 1.0, 1.0], yaw_deg: -45}
initial:
  position: [0, 0, 1]    # starts hovering at the first waypoint
simulation:
  duration_s: 20
  dynamics_step_s: 0.001
  controller_period_s: 0.001
  log_rate_hz: 100
# Video: the auto camera (3/4 view, the airframe kept large) and the steps' lesson in the panels: the
# position against its reference, the four rotor speeds that make each step (the layout's lesson), the tilt.
render:
  title: "quad_x: step waypoints"
panels:
  layout: right
  groups: [position, rotors, attitude]
