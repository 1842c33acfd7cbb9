# Window-cleaning quadrotor (coursework example, paper section 4.2): a quad_x sweeps a wall in a raster
# pattern with a cleaning brush on a rigid boom. The renderer draws the scene's own meshes (parts) and the
# wall (a world box). Wall contact forces are not modelled yet: the brush stops 2 cm short of the wall.
# Airframe, controller and simulation values are the defaults (see default.yaml for every key).
airframe:
  preset: quad_x

reference:
  interpolation: minimum_jerk
  waypoints:
    - {t: 0,  position: [0.55, -1.0, 0.0]}
    - {t: 2,  position: [0.55, -1.0, 0.8]}
    - {t: 5,  position: [0.55,  1.0, 0.8]}
    - {t: 6.5, position: [0.55, 1.0, 1.3]}
    - {t: 9.5, position: [0.55, -1.0, 1.3]}
    - {t: 11, position: [0.55, -1.0, 1.8]}
    - {t: 14, position: [0.55,  1.0, 1.8]}

initial:
  position: [0.55, -1.0, 0.0]

simulation:
  duration_s: 16

world:  # the model's surroundings: sim/ and the renderer read the same list
  objects:
    - {shape: box, position_m: [1.12, 0.0, 1.5], size_m: [0.06, 4.0, 3.0], color: [0.62, 0.78, 0.88], friction: 0.3}  # the window

render:
  title: "window cleaner"
  camera: {mode: follow, distance_m: 1.6, height_m: 0.5}
  parts:
    # meshes/examples: arm_link.obj is a 0.40 m boom along +x with its joint at the origin,
    # brush.obj a cleaning head with its bristles towards +x.
    - {name: boom, mesh: examples/arm_link.obj, position_m: [0.08, 0.0, -0.03], color: [0.95, 0.85, 0.2]}
    - {name: brush, parent: boom, mesh: examples/brush.obj, position_m: [0.40, 0.0, 0.0], color: [0.2, 0.75, 0.8]}
