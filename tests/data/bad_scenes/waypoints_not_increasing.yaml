# Intentional error: the third waypoint's time goes back.
# expect: tests/data/bad_scenes/waypoints_not_increasing.yaml:8: field 'reference.waypoints[2].t': 3 s is not after the previous waypoint's 4 s
reference:
  interpolation: step
  waypoints:
    - {t: 0, position: [0, 0, 1]}
    - {t: 4, position: [1, 0, 1]}
    - {t: 3, position: [1, 1, 1]}
