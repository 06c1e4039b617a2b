# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller impedance_force_tracking --budget 48` (seed 1): 48 evaluations,
# cost 0.6999175912386941 (the defaults: 18.706615118073046); the cost and the tuning runs: docs/arena/README.md.
#   inertia = 0.6545604308622884 (searched log-uniformly in [0.3, 4.8], default 1.2)
#   damping = 59.999999999999986 (searched log-uniformly in [3.75, 60], default 15)
#   stiffness = 18.298777111183433 (searched log-uniformly in [15, 240], default 60)
#   adaptation.rate = 0.029375081988300904 (searched log-uniformly in [0.0075, 0.12], default 0.03)
# Use: fuzzyforce run SCENARIO --set 'controller={type: impedance_force_tracking, inertia: 0.6545604308622884, damping: 59.999999999999986, stiffness: 18.298777111183433, adaptation: {rate: 0.029375081988300904}}'
controller:
  type: impedance_force_tracking
  inertia: 0.6545604308622884
  damping: 59.999999999999986
  stiffness: 18.298777111183433
  adaptation:
    rate: 0.029375081988300904
