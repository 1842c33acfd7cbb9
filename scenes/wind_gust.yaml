# A Hummingbird hovering at 1.5 m is hit by a 1-cosine gust (peak 6 m/s at t = 3 s, blowing towards +x and
# a little +y), with RotorPy's drag coefficients. The cascade PID (default gains) is pushed 0.6 m downwind
# and flies back within 5 cm by t = 6 s; what is left (3.7 cm at 10 s) is the velocity integral the gust
# wound up, bleeding off with a time constant of about 25 s (raise controller.velocity.ki to shorten it).
# `rotorlab run` draws the wind as a cyan arrow; the panels show the position error and the wind.
# docs/reference/scene.md "aerodynamics" and "wind" have every key.
airframe:
  preset: quad_x
controller:
  type: cascade_pid      # default gains
reference:
  waypoints:
    - {t: 0, position: [0.0, 0.0, 1.5]}
initial:
  position: [0, 0, 1.5]
aerodynamics: {}         # RotorPy's Hummingbird: c_Dx 0.5e-2, c_Dy 0.5e-2, c_Dz 1e-2, k_d 1.19e-4, k_z 2.32e-4, k_h 3.39e-3
wind:
  gust: {amplitude_m_s: 6, direction: [1, 0.5, 0], start_s: 2, duration_s: 2}
  # Add turbulence (MIL-F-8785C Dryden, seeded):
  # dryden: {sigma_m_s: [0.5, 0.5, 0.25], length_scale_m: [20, 20, 3], airspeed_m_s: 2, seed: 1}
simulation:
  duration_s: 10
  dynamics_step_s: 0.001
  log_rate_hz: 100
render:
  title: "1-cosine gust, 6 m/s"
  # Still, from the side and close: the 0.6 m push downwind and the way back read against the grid (a
  # following camera would move with the airframe and hide it).
  camera: {mode: fixed, position_m: [0.3, -2.2, 1.8], target_m: [0.3, 0.0, 1.1]}
  msaa: 4
  shadows: true
panels:
  layout: right
  groups: [position_error, wind, attitude]
