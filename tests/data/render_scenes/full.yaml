# Every key of the render section, with values different from the defaults.
render:
  width: 640
  height: 360
  fps: 25
  speed: 0.5
  start_s: 1.5
  end_s: 9
  crf: 18
  preset: medium
  gl: egl
  msaa: 8
  shadows: false
  hud: false
  title: "Lab 3: hover"
  trail: false
  reference_path: false
  body_axes: true
  hide_default_airframe: true
  camera:
    mode: follow
    position_m: [1, 2, 3]
    target_m: [0, 0, 0.5]
    fov_deg: 60
    distance_m: 5
    height_m: 2
    orbit_period_s: 12
  world:
    - {shape: box, position_m: [2, 0, 1], size_m: [0.1, 4, 2], roll_pitch_yaw_deg: [0, 0, 90], color: [0.9, 0.9, 1]}
    - {mesh: cube.obj, position_m: [-2, 0, 0.5], color: [0.2, 0.6, 0.2]}
  parts:
    - {name: base, mesh: cube.obj, position_m: [0, 0, -0.1], scale: 0.1}
    - {name: link, mesh: cube.obj, parent: base, joint: q1, joint_axis: [0, 0, 2],
       roll_pitch_yaw: [0.1, 0.2, 0.3], color: [1, 0.5, 0]}
