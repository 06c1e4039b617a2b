# Huang, Ge, Lee, "Fuzzy unidirectional force control of constrained robotic manipulators",
# Fuzzy Sets and Systems 134 (2003) 135-146, Section 4: the fuzzy unidirectional controller
# (Figs. 7-10), run through the URDF model layer: the same arm read from robots/planar_2link.urdf
# as a SerialChain with task: planar, so the general n-joint dynamics carry the paper's study
# (its timeseries equals huang2003-fuzzy's to 1e-9: tests/sim/urdf_run_test.cpp). Values marked
# "paper" are printed there; "our choice" marks what the paper leaves open. Keys: docs/scenario.md.
name: huang2003-urdf

robot:
  type: urdf
  file: ../robots/planar_2link.urdf  # paper: l_i = 0.6 m, m_i = 0.1 kg, I_i = 0.3 kg m^2, com mid-link
  base: base
  tip: tool
  task: planar
  gravity: [0.0, -9.81, 0.0]  # our choice, as in huang2003-fuzzy

surface:
  type: circle              # paper: (x - 0.8)^2 + (y + 0.4)^2 = 0.09
  center: [0.8, -0.4]
  radius: 0.3
  solid: inside             # our choice: the disc is the workpiece, contact from outside

contact:                    # our choice: the paper does not model the environment
  model: kelvin_voigt
  stiffness: 1.0e4          # N/m
  damping: 0.0              # N s/m

trajectory:
  type: circle              # paper eq. 21-22: x_d = 0.8 - 0.3 sin t, y_d = -0.4 + 0.3 cos t
  center: [0.8, -0.4]
  radius: 0.3
  angular_velocity: 1.0     # rad/s
  phase: 0.0

force:
  desired: 10.0             # paper: f_dm = 10 N
  max: 12.0                 # paper: f_max = 12 N
  min: 1.0                  # paper: f_min = 1 N

disturbances:
  - start: 2.0              # paper: at t = 2 s
    duration: 0.06          # paper: lasts 0.06 s
    magnitude: 2.0          # paper: ||f~|| = 2 (N)
    direction: outward_normal  # our choice: the paper does not print the direction

controller:
  type: fuzzy_unidirectional  # paper: Fuzzy Rules Set 2 with eq. 7 and 20, k_m = lambda d_m
  inertia: 1.2              # paper: m_m = 1.2
  fuzzy:
    d_small: 5              # paper: d_s = 5
    d_medium: 15            # paper: d_med = 15
    d_big: 25               # paper: d_b = 25
    lambda: 5               # paper: lambda = 5
    k_p: 1                  # paper: k_p = k_n = 1
    k_n: 1

initial:                    # our choice: the paper does not print the initial state
  at: reference
  velocity: zero
  q_rest: [-1.0, 1.5]       # the iterative IK starts on the paper's branch (elbow positive)

simulation:                 # our choice: the paper does not print the time span or the solver
  duration: 10.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3     # our choice

metrics:
  from: 0.5                 # our choice: skip the initial transient
