# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller impedance --budget 48` (seed 1): 48 evaluations,
# cost 0.7159813442329859 (the defaults: 17.42974021679115); the cost and the tuning runs: docs/arena/README.md.
#   inertia = 0.6743618855023669 (searched log-uniformly in [0.3, 4.8], default 1.2)
#   damping = 59.999999999999986 (searched log-uniformly in [3.75, 60], default 15)
#   stiffness = 22.730706477266402 (searched log-uniformly in [15, 240], default 60)
# Use: fuzzyforce run SCENARIO --set 'controller={type: impedance, inertia: 0.6743618855023669, damping: 59.999999999999986, stiffness: 22.730706477266402}'
controller:
  type: impedance
  inertia: 0.6743618855023669
  damping: 59.999999999999986
  stiffness: 22.730706477266402
