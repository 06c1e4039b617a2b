# An example rule base of one's own (controller type fuzzy_rule_base; format in
# docs/scenario.md, "controller.rule_base"), not from the paper: it reads only the force-band
# signals A and B and tunes both d_m and k_m. When the force falls below f_min (A positive: the
# tool is being pulled off) it stiffens and damps the target impedance to hold the tool on the
# surface; inside the band its medium terms are the paper's impedance (d_m = 15, k_m = 60 as in
# huang2003-impedance.yaml; at f_m = 10 N the soft "above f_max" rule still weighs 1.8 %, so
# k_m = 59.3); above f_max (B negative) it softens the stiffness.
# Everything but the controller is huang2003-fuzzy.yaml. sweeps/margin-vs-stiffness-rule-base.yaml
# compares its contact margin with the paper's two controllers.
name: rule-base-force-aware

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
  inertia: 1.2              # as the paper's m_m
  rule_base:
    inputs:
      A: {k_p: 2, k_n: 2}   # A = f_min - f_m: sigmoids about 2 N wide
      B: {k_p: 2, k_n: 2}   # B = f_max - f_m
    outputs:
      d_m: {small: 15, medium: 15, big: 45}   # N s/m
      k_m: {small: 20, medium: 60, big: 300}  # N/m
    rules:
      - {if: {A: positive}, then: {d_m: big, k_m: big}}                    # below f_min
      - {if: {A: negative, B: positive}, then: {d_m: medium, k_m: medium}} # in the band
      - {if: {B: negative}, then: {d_m: medium, k_m: small}}               # above f_max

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
