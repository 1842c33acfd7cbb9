# Controller comparison (docs/rendering.md "Several runs in one video"): the same Hummingbird quad_x and the same step
# waypoints flown by cascade_pid, geometric and backstepping (one file each, only controller.type and the
# title differ), default gains. One video of all three:
#   for c in cascade_pid geometric backstepping; do
#     ./build/rotorlab simulate scenes/compare_controllers/$c.yaml -o out/compare/$c; done
#   ./build/rotorlab render --layout overlay -o out/compare/video \
#     --trajectory out/compare/cascade_pid/trajectory.csv --trajectory out/compare/geometric/trajectory.csv \
#     --trajectory out/compare/backstepping/trajectory.csv --scene scenes/compare_controllers/cascade_pid.yaml \
#     --scene scenes/compare_controllers/geometric.yaml --scene scenes/compare_controllers/backstepping.yaml
#   ./build/rotorlab analyze -o out/compare/report --trajectory out/compare/cascade_pid/trajectory.csv \
#     --trajectory out/compare/geometric/trajectory.csv --trajectory out/compare/backstepping/trajectory.csv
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
  type: geometric
reference:
  interpolation: step        # steps: what analyze's overshoot / rise / settling numbers measure
  waypoints:
    - {t: 0.0,  position: [0.0, 0.0, 1.0], yaw_deg: 0}
    - {t: 1.0,  position: [2.0, 0.0, 1.0]}
    - {t: 6.0,  position: [2.0, 2.0, 2.0], yaw_deg: 90}
    - {t: 11.0, position: [0.0, 0.0, 1.0], yaw_deg: 0}
initial:
  position: [0, 0, 1]
simulation:
  duration_s: 16
  log_rate_hz: 100
render:
  title: "geometric"
  camera: {mode: auto}
panels:
  layout: right
  groups: [position, attitude, rotors]   # tracking against the reference, the tilt it takes, the effort
