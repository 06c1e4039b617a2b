# Monte Carlo: 500 random pulses (time, magnitude, direction), each applied to both paper
# controllers (1000 runs; the same 500 pulses for both, so the difference is the controller's).
#   fuzzyforce sweep sweeps/monte-carlo-disturbance.yaml --out out/monte-carlo --jobs 0
# The figure: the smallest normal force after the pulse against its magnitude, per controller.
base: ../scenarios/huang2003-fuzzy.yaml
set:
  disturbances[0].direction: normal_angle  # f~ = magnitude (cos(angle) n + sin(angle) t)
axes:
  - key: controller.type
    values: [impedance, fuzzy_unidirectional]
    with: {impedance: {base: ../scenarios/huang2003-impedance.yaml}}
random:
  count: 500
  seed: 7
  draws:
    - {key: "disturbances[0].start", uniform: [1.0, 8.0]}
    - {key: "disturbances[0].magnitude", uniform: [0.0, 10.0]}
    - {key: "disturbances[0].angle", uniform: [0.0, 360.0]}
plot: {metric: min_normal_force_after_disturbance_N, x: "disturbances[0].magnitude"}
