# A quadrotor whose rotors top out at 500 rad/s, 7 % above its hover speed (469 rad/s, so at most 1.14 g of
# thrust), told to climb 5 m at once: the climb pins the rotors at their limit for well over half a second,
# which the flight checks report as saturation (tests/app/simulate_cli_test.cc).
airframe:
  preset: quad_x
  max_speed_rad_s: 500
controller:
  type: cascade_pid
reference:
  interpolation: step
  waypoints:
    - {t: 0, position: [0, 0, 1]}
    - {t: 1, position: [0, 0, 6]}
initial:
  position: [0, 0, 1]
simulation:
  duration_s: 6
  log_rate_hz: 100
