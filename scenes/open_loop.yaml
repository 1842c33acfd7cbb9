# Open loop on the full 6-DoF model: the "controller" plays a schedule of fixed inputs and ignores the
# state (compare exercise A on the planar model). Each entry holds until the next one, and gives either
#   thrust [N] along body z and torque [N m] (body x, y, z) -> through the inverse mixer, or
#   rotor_speeds [rad/s], one per rotor (motor i is w_i; numbering in docs/models/dynamics.md "Airframes").
# Default Hummingbird quad_x: m g = 4.905 N, hover speed sqrt(4.905 / (4 * 5.57e-6)) = 469.2 rad/s.
airframe:
  preset: quad_x
controller:
  type: open_loop
  schedule:
    - {t: 0.0, thrust: 4.905, torque: [0, 0, 0]}          # hover
    - {t: 1.0, thrust: 4.905, torque: [0.002, 0, 0]}      # roll torque: rolls and slides towards -y
    - {t: 1.3, thrust: 4.905, torque: [-0.002, 0, 0]}     # stop the roll
    - {t: 1.6, thrust: 4.905, torque: [0, 0, 0.001]}      # yaw torque: spins up about z
    - {t: 2.5, rotor_speeds: [480, 480, 480, 480]}        # a little above hover: climbs
    - {t: 4.0, rotor_speeds: [0, 0, 0, 0]}                # motors off: falls
initial:
  position: [0, 0, 20]
simulation:
  duration_s: 5
  dynamics_step_s: 0.001
  log_rate_hz: 100

# Video: from the side, the inputs and what they do: the rotor speeds the schedule sets, the
# roll it starts and stops, and the height (climb, then the fall with the motors off).
render:
  title: "open loop: fixed inputs"
  camera: {mode: auto, azimuth_deg: -90}   # from -y: the roll it starts and stops reads as a tilt
panels:
  layout: right
  groups: [rotors, attitude, position]
