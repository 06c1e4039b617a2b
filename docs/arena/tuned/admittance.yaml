# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller admittance --budget 48` (seed 1): 48 evaluations,
# cost 0.20965235962053475 (the defaults: 2.586727403483727); the cost and the tuning runs: docs/arena/README.md.
#   admittance.normal.mass = 0.34074423148910116 (searched log-uniformly in [0.25, 4], default 1)
#   admittance.normal.damping = 234.2197685285712 (searched log-uniformly in [75, 1200], default 300)
#   inner_loop.bandwidth = 79.99999999999997 (searched log-uniformly in [5, 80], default 20)
# Use: fuzzyforce run SCENARIO --set 'controller={type: admittance, admittance: {normal: {mass: 0.34074423148910116, damping: 234.2197685285712}}, inner_loop: {bandwidth: 79.99999999999997}}'
controller:
  type: admittance
  admittance:
    normal:
      mass: 0.34074423148910116
      damping: 234.2197685285712
  inner_loop:
    bandwidth: 79.99999999999997
