# Tuned by `fuzzyforce tune scenarios/huang2003-fuzzy.yaml --controller unidirectional --budget 48` (seed 1): 48 evaluations,
# cost 0.38905696875913454 (the defaults: 2.4849857809918894); the cost and the tuning runs: docs/arena/README.md.
#   force_gain = 0.9 (searched linearly in [0, 0.9], default 0)
#   integral_rate = 8.177875259492156 (searched log-uniformly in [5, 80], default 20)
#   normal_damping = 3586.1594883388516 (searched log-uniformly in [300, 4800], default 1200)
#   floor_gain = 1.7522988335991387 (searched linearly in [0, 8], default 2)
# Use: fuzzyforce run SCENARIO --set 'controller={type: unidirectional, force_gain: 0.9, integral_rate: 8.177875259492156, normal_damping: 3586.1594883388516, floor_gain: 1.7522988335991387}'
controller:
  type: unidirectional
  force_gain: 0.9
  integral_rate: 8.177875259492156
  normal_damping: 3586.1594883388516
  floor_gain: 1.7522988335991387
