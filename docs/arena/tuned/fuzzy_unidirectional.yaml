# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller fuzzy_unidirectional --budget 48` (seed 1): 48 evaluations,
# cost 0.7263611160605126 (the defaults: 17.451551605198063); the cost and the tuning runs: docs/arena/README.md.
#   inertia = 0.6743618855023669 (searched log-uniformly in [0.3, 4.8], default 1.2)
#   fuzzy.d_scale = 4 (searched log-uniformly in [0.25, 4], default 1)
#   fuzzy.lambda = 1.25 (searched log-uniformly in [1.25, 20], default 5)
# Use: fuzzyforce run SCENARIO --set 'controller={type: fuzzy_unidirectional, inertia: 0.6743618855023669, fuzzy: {d_small: 20, d_medium: 60, d_big: 100, lambda: 1.25, k_p: 1, k_n: 1}}'
controller:
  type: fuzzy_unidirectional
  inertia: 0.6743618855023669
  fuzzy:
    d_small: 20
    d_medium: 60
    d_big: 100
    lambda: 1.25
    k_p: 1
    k_n: 1
