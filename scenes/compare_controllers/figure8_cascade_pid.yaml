# Controller comparison on a smooth path: the same Hummingbird quad_x flies the same figure-8 (Lissajous, x
# 3 m by y 1.5 m, 8 s per lap, 2 laps, 3 s ramps in and out so it starts and stops at rest) with each of
# cascade_pid, geometric and backstepping, default gains; only controller.type and the title differ between
# figure8_cascade_pid.yaml, figure8_geometric.yaml and figure8_backstepping.yaml. The reference gives velocity,
# acceleration, jerk and snap (docs/models/references.md), which the geometric and backstepping controllers feed
# forward; the cascade uses velocity and acceleration only. Their tracking RMS: docs/models/controllers.md.
#   for c in cascade_pid geometric backstepping; do
#     ./build/rotorlab simulate scenes/compare_controllers/figure8_$c.yaml -o out/figure8/$c; done
#   ./build/rotorlab render --layout overlay -o out/figure8/video \
#     --trajectory out/figure8/cascade_pid/trajectory.csv --trajectory out/figure8/geometric/trajectory.csv \
#     --trajectory out/figure8/backstepping/trajectory.csv --scene scenes/compare_controllers/figure8_cascade_pid.yaml \
#     --scene scenes/compare_controllers/figure8_geometric.yaml --scene scenes/compare_controllers/figure8_backstepping.yaml
model: multirotor
airframe:
  preset: quad_x
  mass_kg: 0.5
  inertia_kg_m2: [3.65e-3, 3.68e-3, 7.03e-3]
  arm_length_m: 0.17
  thrust_factor: 5.57e-6
  drag_factor: 1.36e-7
  max_speed_rad_s: 1500
  motor_time_constant_s: 0.005
  propeller_radius_m: 0.1
controller:
  type: cascade_pid
reference:
  figure8: {center: [0, 0, 1.5], size_m: [3, 1.5, 0], period_s: 8, laps: 2, ramp_s: 3, start_s: 1}
initial:
  position: [0, 0, 1.5]    # the figure-8 starts at its centre, where the loops cross
simulation:
  duration_s: 22
  log_rate_hz: 100
render:
  title: "figure-8: cascade_pid"
  camera: {mode: auto}
panels:
  layout: right
  groups: [position, attitude, rotors]   # tracking against the reference, the tilt it takes, the effort
