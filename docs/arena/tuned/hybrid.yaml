# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller hybrid --budget 48` (seed 1): 48 evaluations,
# cost 0.37334662372983546 (the defaults: 1.821143866826006); the cost and the tuning runs: docs/arena/README.md.
#   force_gains.kp = 1 (searched linearly in [0, 1], default 0)
#   force_gains.ki = 79.99999999999997 (searched log-uniformly in [5, 80], default 20)
#   force_gains.damping = 399.9999999999999 (searched log-uniformly in [25, 400], default 100)
# Use: fuzzyforce run SCENARIO --set 'controller={type: hybrid, force_gains: {kp: 1, ki: 79.99999999999997, damping: 399.9999999999999}}'
controller:
  type: hybrid
  force_gains:
    kp: 1
    ki: 79.99999999999997
    damping: 399.9999999999999
