# Contour following on a meshed part: the UR5e-class arm follows a closed rectangle of waypoints
# (quintic rest-to-rest segments) on the top of workpieces/part.stl (a rounded block 0.2 x 0.15 x
# 0.08 m, 76800 triangles), at 10 N with the tool along the mesh's smooth normal.
# Keys: docs/scenario.md.
name: ur5e-mesh-contour

robot:
  type: urdf
  file: ../robots/ur5e.urdf
  base: base_link
  tip: tool0
  task: pose                  # 6 joints, 6 task rows: square, no null space
  tool: {xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}  # a 10 cm polishing tool
  gravity: [0.0, 0.0, -9.81]

surface:
  type: mesh
  file: ../workpieces/part.stl
  origin: [0.45, 0.0, 0.0]    # the centre of the block's base
  solid: inside

contact:
  model: kelvin_voigt
  stiffness: 1.0e4
  damping: 0.0

trajectory:
  type: waypoints
  # on the block's top (z between 0.0785 and 0.0794 m along this path), not projected: the
  # projection of a path onto a faceted mesh has a kink at every facet edge, and its
  # acceleration there spikes the torque (to 1.5 kN m in single samples with project: true,
  # scripts/mesh-facets.sh); at z = 0.078 m the reference is at most 1.4 mm inside the part,
  # which the force loop absorbs
  points: [[0.40, -0.04, 0.078], [0.50, -0.04, 0.078], [0.50, 0.04, 0.078], [0.40, 0.04, 0.078], [0.40, -0.04, 0.078]]
  time_law: quintic
  durations: [2.5, 2.0, 2.5, 2.0]
  project: false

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
  duration: 9.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3

metrics:
  from: 0.5
