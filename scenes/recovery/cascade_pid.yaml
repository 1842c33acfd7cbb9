# Recovery from upside down (docs/rendering.md "Several runs in one video"): released at rest at 170 degrees of roll, 6 m up,
# asked to hover where it is (2.5 s). The geometric controller (Lee et al. 2010) rights itself in about 1.4 s and
# loses about 2 m; the cascade PID cannot: its thrust F_d . z_B is 0 while z_B points down, so the mixer
# has nothing to make torque from, and it falls (up to 11 m/s) until it crashes into the floor upside down
# (logged touchdown_speed 7.1 m/s at 1.11 s, shown in the HUD; the impact throws it over and its thrust then
# carries it up).
# Ends off its last waypoint: the cascade cannot recover from 170 degrees, which is the lesson.
#   for c in geometric cascade_pid; do ./build/rotorlab simulate scenes/recovery/$c.yaml -o out/recovery/$c; done
#   ./build/rotorlab render --layout split -o out/recovery/video --scene scenes/recovery/geometric.yaml \
#     --scene scenes/recovery/cascade_pid.yaml --trajectory out/recovery/geometric/trajectory.csv \
#     --trajectory out/recovery/cascade_pid/trajectory.csv
model: multirotor
airframe:
  preset: quad_x
controller:
  type: cascade_pid
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 6.0], yaw_deg: 0}
initial:
  position: [0, 0, 6]
  roll_pitch_yaw_deg: [170, 0, 0]
simulation:
  duration_s: 2.5
  log_rate_hz: 100
render:
  title: "cascade_pid from 170 deg roll"
  camera: {mode: follow, distance_m: 2.4, height_m: 0.2}  # level with it: the trail rises behind, not in front
