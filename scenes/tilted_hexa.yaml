# Tilted hexarotor: six rotors on a hexa_plus layout (arm 0.17 m, rotor 1 on +x, counter-clockwise),
# each thrust axis tilted 20 deg about its own arm, alternately one way and the other, so the rotors push
# slightly sideways and the yaw authority grows (the tilt moment adds to the rotor drag torque).
# Axis of rotor i at arm angle phi_i: cos(20 deg) z + s_i sin(20 deg) [-sin phi_i, cos phi_i, 0], with
# s_i = -1 for the CCW (odd) rotors and +1 for the CW (even) ones; equal speeds give no net sideways force.
# Motors and propellers: the default Hummingbird values (scenes/default.yaml). Only cos 20 deg = 0.94 of
# each thrust lifts, so the hover speed is sqrt(m g / (6 C_T cos 20 deg)) = 395 rad/s.
airframe:
  preset: custom
  arm_length_m: 0.17     # drawn by the renderer; the rotor positions below are what the model uses
  rotors:
    - {position_m: [0.1700, 0.0000, 0.0000], axis: [0.0000, -0.3420, 0.9397], spin: ccw}   # rotor 1 at 0 deg, tilted -20 deg about its arm
    - {position_m: [0.0850, 0.1472, 0.0000], axis: [-0.2962, 0.1710, 0.9397], spin: cw}   # rotor 2 at 60 deg, tilted +20 deg about its arm
    - {position_m: [-0.0850, 0.1472, 0.0000], axis: [0.2962, 0.1710, 0.9397], spin: ccw}   # rotor 3 at 120 deg, tilted -20 deg about its arm
    - {position_m: [-0.1700, 0.0000, 0.0000], axis: [0.0000, -0.3420, 0.9397], spin: cw}   # rotor 4 at 180 deg, tilted +20 deg about its arm
    - {position_m: [-0.0850, -0.1472, 0.0000], axis: [-0.2962, 0.1710, 0.9397], spin: ccw}   # rotor 5 at 240 deg, tilted -20 deg about its arm
    - {position_m: [0.0850, -0.1472, 0.0000], axis: [0.2962, 0.1710, 0.9397], spin: cw}   # rotor 6 at 300 deg, tilted +20 deg about its arm
controller:
  type: cascade_pid
reference:
  interpolation: step
  waypoints:
    - {t: 0,  position: [0.0, 0.0, 1.0], yaw_deg: 0}
    - {t: 4,  position: [1.0, 0.0, 1.5]}
    - {t: 8,  position: [1.0, 1.0, 1.5], yaw_deg: 90}
    - {t: 12, position: [0.0, 1.0, 1.0], yaw_deg: -45}
initial:
  position: [0, 0, 1]
simulation:
  duration_s: 20
  dynamics_step_s: 0.001
  log_rate_hz: 100
# render: the renderer's section goes here (docs/rendering.md; every key: docs/reference/scene.md "render").

render:
  title: "tilted hexarotor (20 deg rotor tilt)"
  camera: {mode: follow, distance_m: 1.6, height_m: 0.4}   # close and low: the tilted discs read
panels:                  # level attitude and yaw while it flies the steps
  layout: right
  groups: [position, attitude]
