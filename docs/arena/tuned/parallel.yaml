# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller parallel --budget 48` (seed 1): 48 evaluations,
# cost 0.5710010241549703 (the defaults: 16.49565725524134); the cost and the tuning runs: docs/arena/README.md.
#   force_gains.kp = 0.004 (searched log-uniformly in [0.00025, 0.004], default 0.001)
#   force_gains.ki = 0.03095751676897155 (searched log-uniformly in [0.0025, 0.04], default 0.01)
#   position.damping = 159.99999999999994 (searched log-uniformly in [10, 160], default 40)
# Use: fuzzyforce run SCENARIO --set 'controller={type: parallel, force_gains: {kp: 0.004, ki: 0.03095751676897155}, position: {damping: 159.99999999999994}}'
controller:
  type: parallel
  force_gains:
    kp: 0.004
    ki: 0.03095751676897155
  position:
    damping: 159.99999999999994
