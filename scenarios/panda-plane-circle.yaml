# The paper's task in 3-D: the Panda-class arm (robots/panda.urdf) traces a circle of radius 0.1 m
# at 1 rad/s on a plane tilted by 10 degrees, pressing 10 N along its normal, with the paper's
# 2 N outward pulse at t = 2 s; the tool axis is held along the inward normal (task: pose).
# Everything else is the paper's fuzzy controller (docs/huang2003/report.md). Keys: docs/scenario.md.
name: panda-plane-circle

robot:
  type: urdf
  file: ../robots/panda.urdf
  base: panda_link0
  tip: panda_link8
  task: pose
  tool: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}  # a 10 cm tool along the flange axis
  gravity: [0.0, 0.0, -9.81]

surface:
  type: plane                 # tilted 10 degrees about the base y axis
  point: [0.5, 0.0, 0.3]
  normal: [0.17364817766693033, 0.0, 0.984807753012208]
  solid: inside               # the workpiece lies below the plane

contact:
  model: kelvin_voigt
  stiffness: 1.0e4            # N/m, as in the paper's study
  damping: 0.0

trajectory:
  type: circle                # in the plane, about its normal
  center: [0.5, 0.0, 0.3]
  normal: [0.17364817766693033, 0.0, 0.984807753012208]
  radius: 0.1
  angular_velocity: 1.0
  phase: 0.0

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
  duration: 8.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3

metrics:
  from: 0.5
