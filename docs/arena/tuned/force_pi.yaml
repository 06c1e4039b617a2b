# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller force_pi --budget 48` (seed 1): 48 evaluations,
# cost 0.43731914535945676 (the defaults: 1.756289875465409); the cost and the tuning runs: docs/arena/README.md.
#   force_gains.kp = 1 (searched linearly in [0, 1], default 0)
#   force_gains.ki = 40 (searched log-uniformly in [2.5, 40], default 10)
#   force_gains.damping = 399.9999999999999 (searched log-uniformly in [25, 400], default 100)
# Use: fuzzyforce run SCENARIO --set 'controller={type: force_pi, force_gains: {kp: 1, ki: 40, damping: 399.9999999999999}}'
controller:
  type: force_pi
  force_gains:
    kp: 1
    ki: 40
    damping: 399.9999999999999
