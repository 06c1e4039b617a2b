# A fuzzy rule base declared in the scenario file (controller type fuzzy_rule_base): here the
# paper's Fuzzy Rules Set 2 written out rule by rule, so that this scenario runs exactly what
# huang2003-fuzzy.yaml runs (the tests check the two time series agree to rounding). Edit the
# rules, add inputs (n_de, n_e, s, A, B) or a k_m output to try a rule base of your own; the
# format is in docs/scenario.md ("controller.rule_base"). Everything else is huang2003-fuzzy.yaml.
name: huang2003-rule-base

robot:
  type: planar_2link
  link_lengths: [0.6, 0.6]  # paper: l_i = 0.6 m
  masses: [0.1, 0.1]        # paper: m_i = 0.1 kg
  com: [0.3, 0.3]           # paper: "the mass center of each link is ... in the middle"
  inertias: [0.3, 0.3]      # paper: I_i = 0.3 kg m^2
  gravity: [0.0, -9.81]     # our choice: the paper has G_r(q) but does not print g or the plane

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
  type: fuzzy_rule_base
  inertia: 1.2              # paper: m_m = 1.2
  rule_base:
    lambda: 5               # paper: lambda = 5, in s (eq. 18) and k_m = lambda d_m (eq. 19)
    inputs:                 # signal: slopes of positive (eq. 13) and negative (eq. 14)
      s: {k_p: 1, k_n: 1}   # s = n^T de + lambda n^T e (eq. 18)
      A: {k_p: 1, k_n: 1}   # A = e_fm - e_fmax = f_min - f_m
      B: {k_p: 1, k_n: 1}   # B = e_fm - e_fmin = f_max - f_m
    outputs:
      d_m: {small: 5, medium: 15, big: 25}  # paper: d_s, d_med, d_b
    rules:                  # Fuzzy Rules Set 2, in the paper's order
      - {if: {s: positive, A: positive}, then: {d_m: small}}
      - {if: {s: positive, B: negative}, then: {d_m: big}}
      - {if: {s: negative, A: positive}, then: {d_m: big}}
      - {if: {s: negative, B: negative}, then: {d_m: small}}
      - {if: {A: negative, B: positive}, then: {d_m: medium}}

initial:                    # our choice: the paper does not print the initial state
  at: reference
  elbow: positive
  velocity: zero

simulation:                 # our choice: the paper does not print the time span or the solver
  duration: 10.0
  dt: 1.0e-4
  integrator: rk4
  control_period: 0.0

output:
  sample_period: 1.0e-3     # our choice

metrics:
  from: 0.5                 # our choice: skip the initial transient
