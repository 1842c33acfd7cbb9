# Take-off from the floor and landing: the Hummingbird stands on its four landing feet with the
# motors at rest, climbs to 1 m, flies 1 m forward and lands on a waypoint at z = 0 (its CoG target at
# floor level: the feet stop it; the cascade PID's landed rule, controller `landing:`, sees the gear's switch
# on while the reference descends into the floor and ramps the motors down to rest). The contact element
# logs each foot's force (c_foot1_fx ... c_foot4_on) and the touchdown speed (touchdown_speed, m/s).
airframe:
  preset: quad_x

contact: {}   # the preset's landing feet (foot1..foot4) against the world: the ground at z = 0

initial:
  # The feet just touch: the skid ends sit 0.0632 m under the CoG (0.093 m x 0.68, the gear's scale).
  position: [0, 0, 0.0632]
  rotor_speeds: [0, 0, 0, 0]

reference:
  interpolation: minimum_jerk
  waypoints:
    - {t: 0,  position: [0, 0, 0.0632]}
    - {t: 1,  position: [0, 0, 0.0632]}
    - {t: 3,  position: [0, 0, 1.0]}
    - {t: 5,  position: [1, 0, 1.0]}
    - {t: 6,  position: [1, 0, 1.0]}
    - {t: 10, position: [1, 0, 0.0]}

simulation:
  duration_s: 12

render:
  title: "take-off and landing"
  camera: {mode: follow, distance_m: 1.4, height_m: 0.5}
  forces: {contact: true, rotors: true, scale_m_per_N: 0.1}   # arrows: 0.1 m per newton
  reference_path: false  # the reference climbs and descends through the airframe; the panel shows it
panels:                  # the feet's forces handing the weight over to the rotors, and back
  layout: right
  groups: [contact, position, rotors]
