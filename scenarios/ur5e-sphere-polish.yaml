# Polishing a spherical cap: the UR5e-class arm (robots/ur5e.urdf) runs a raster of five lanes
# over the top of a sphere of radius 0.3 m, projected onto it, pressing 10 N with Coulomb
# friction 0.3 (regularized), the tool axis along the inward normal (task: pose); the paper's fuzzy
# controller with its 2 N pulse at t = 2 s. Keys: docs/scenario.md.
name: ur5e-sphere-polish

robot:
  type: urdf
  file: ../robots/ur5e.urdf
  base: base_link
  tip: tool0
  task: pose                  # 6 joints, 6 task rows: square, no null space
  tool: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}  # a 10 cm polishing tool
  gravity: [0.0, 0.0, -9.81]

surface:
  type: sphere
  center: [0.45, 0.0, -0.1]
  radius: 0.3                 # the cap's top at z = 0.2
  solid: inside

contact:
  model: kelvin_voigt
  stiffness: 1.0e4
  damping: 0.0
  friction: {coefficient: 0.3, model: regularized, velocity_threshold: 1.0e-3}

trajectory:
  type: raster
  origin: [0.37, -0.08, 0.25]   # above the cap; project: true puts it on the sphere
  u: [1.0, 0.0, 0.0]
  v: [0.0, 1.0, 0.0]
  length: 0.16
  width: 0.16
  lane_spacing: 0.04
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
  q_rest: [3.14159, -1.57, 1.57, -1.57, -1.57, 0.0]  # tool down, elbow up, facing +x of base_link

simulation:
  duration: 12.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3

metrics:
  from: 0.5
