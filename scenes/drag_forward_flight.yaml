# Fast straight legs at 5 m/s out (60 m) and 8 m/s back (100 m), with RotorPy's Hummingbird drag. At a
# steady speed the thrust must be tilted forward to balance the drag (rotor drag k_d w v dominates frame
# drag c_D v^2 at these speeds), so the airframe stays tilted into the direction of flight through each
# leg: 14.4 degrees at 5 m/s (nose down) and 24.3 degrees at 8 m/s (the way back is flown tail first, yaw 0:
# nose up), where without aerodynamics it cruises level. The reference stops dead at -40 m: braking from 8 m/s
# at the 35 degree tilt limit carries the vehicle about 4.6 m past; it comes back and settles on the waypoint
# (the velocity integral lets go of the drag it held instead of winding up behind the limit: docs/models/controllers.md).
# Compare: delete the aerodynamics section.
airframe:
  preset: quad_x
controller:
  type: cascade_pid
  velocity: {kp: [2.5, 2.5, 4.0], ki: [1.0, 1.0, 0.3], integral_limit: [4, 4, 2]}  # integral holds the drag
  max_speed_xy_m_s: 12   # room to catch up on the lag after each turn
  max_tilt_deg: 35
reference:
  interpolation: linear
  waypoints:
    - {t: 0,    position: [0, 0, 2]}
    - {t: 2,    position: [0, 0, 2]}
    - {t: 14,   position: [60, 0, 2]}     # 5 m/s
    - {t: 18,   position: [60, 0, 2]}
    - {t: 30.5, position: [-40, 0, 2]}    # 8 m/s
initial:
  position: [0, 0, 2]
aerodynamics: {}         # RotorPy's Hummingbird coefficients
simulation:
  duration_s: 38
  dynamics_step_s: 0.001
  log_rate_hz: 100
render:
  title: "forward flight with drag: 5 and 8 m/s"
  # From the side (-y) the tilt reads directly; following, low enough that the ground grid streams past.
  camera: {mode: follow, azimuth_deg: -90, distance_m: 1.8, height_m: 0.5}
  trail: false           # along the legs, the trail and reference tubes would cover the airframe
  reference_path: false
  body_axes: false       # the arrows outgrew the airframe; the red front arms and the pitch panel show the tilt
  msaa: 4
  shadows: true
panels:
  layout: right
  groups: [velocity, attitude, rotors]
