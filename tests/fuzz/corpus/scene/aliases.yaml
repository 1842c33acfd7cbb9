airframe: &af
  preset: quad_x
  mass_kg: 1.0
reference:
  waypoints:
    - &w {t: 0, position: [0, 0, 1], yaw_deg: 0}
    - {t: 2, position: [1, 0, 1]}
simulation: {duration_s: 1, log_rate_hz: 10}
render: {title: "aliases <<", width: 64, height: 36}
