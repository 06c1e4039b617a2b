# The whole contact task (the task supervisor, docs/scenario.md "phases and safety"): the
# Panda-class arm starts at rest 2 cm above a stiff tilted plane (1e5 N/m), approaches it at
# 10 mm/s under guard, detects the contact at 1 N, ramps the force to 10 N at 40 N/s and traces
# the circle of panda-plane-circle with the paper's fuzzy controller. A 25 N outward pulse for
# 50 ms at t = 4 s opens the contact: the supervisor brakes the outward motion, approaches again
# and ramps again. At t = 7.5 s it retracts 2 cm and holds. The safety limits stop the run
# (status safety_stop) should the force, the tool speed or the force rate exceed them.
name: panda-plane-reapproach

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
  stiffness: 1.0e5            # N/m: a stiff workpiece (the landing physics, docs/controllers.md)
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

disturbances:                 # an outward pulse that opens the contact
  - start: 4.0
    duration: 0.05
    magnitude: 25.0
    direction: outward_normal

controller:
  type: fuzzy_unidirectional
  inertia: 1.2
  fuzzy: {d_small: 5, d_medium: 15, d_big: 25, lambda: 5, k_p: 1, k_n: 1}
  null_space: {stiffness: 20.0, damping: 5.0}
  orientation: {stiffness: 400.0, damping: 40.0}

initial:
  at: standoff
  standoff: 0.02              # at rest 2 cm off the plane over the circle's start point
  velocity: zero
  q_rest: [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]  # a Panda "ready" posture

phases:
  approach: {speed: 0.01, detect_force: 1.0, timeout: 4.0}
  ramp: {rate: 40.0}
  on_loss: {detect_below: 0.5, hold: 0.005, reapproach: true}
  retract: {at: 7.5, speed: 0.05, distance: 0.02}

safety: {max_force: 30.0, max_tool_speed: 0.5, max_force_rate: 5000.0}  # the pulse throws the tool off at 0.25 m/s

simulation:
  duration: 8.5
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3

metrics:
  from: 0.5
