# An uneven plate: the Panda-class arm runs a raster over workpieces/plate.csv (bumps and dents
# of -2.5 to +4 mm on a 0.4 m plate, a C2 bicubic heightfield), projected onto it, at 10 N with
# the tool axis along the local normal and the paper's 2 N pulse. Keys: docs/scenario.md.
name: panda-heightfield-raster

robot:
  type: urdf
  file: ../robots/panda.urdf
  base: panda_link0
  tip: panda_link8
  task: pose
  tool: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}  # a 10 cm tool along the flange axis
  gravity: [0.0, 0.0, -9.81]

surface:
  type: heightfield
  file: ../workpieces/plate.csv
  origin: [0.3, -0.2, 0.1]    # node (0, 0) of the grid at height 0
  spacing: [0.005, 0.005]
  solid: inside

contact:
  model: kelvin_voigt
  stiffness: 1.0e4
  damping: 0.0

trajectory:
  type: raster
  origin: [0.42, -0.1, 0.11]
  u: [1.0, 0.0, 0.0]
  v: [0.0, 1.0, 0.0]
  length: 0.16
  width: 0.2
  lane_spacing: 0.05
  speed: 0.05
  ramp_time: 0.5
  project: true

force:
  desired: 10.0
  max: 12.0
  min: 1.0

disturbances:
  - start: 2.0
    duration: 0.06
    magnitude: 2.0
    direction: outward_normal

controller:
  type: fuzzy_unidirectional
  inertia: 1.2
  fuzzy: {d_small: 5, d_medium: 15, d_big: 25, lambda: 5, k_p: 1, k_n: 1}
  null_space: {stiffness: 20.0, damping: 5.0}
  orientation: {stiffness: 400.0, damping: 40.0}

initial:
  at: reference
  velocity: zero
  q_rest: [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]  # a Panda "ready" posture


simulation:
  duration: 12.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3

metrics:
  from: 0.5
