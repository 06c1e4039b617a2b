# Contact-retention margin of both paper controllers against the contact stiffness: for each
# controller and stiffness (1e2 to 1e6 N/m, 9 log-spaced values), the smallest outward pulse
# (at 2 s, 0.06 s long, as in the paper) that opens the contact, found by bisection to 0.05 N.
#   fuzzyforce sweep sweeps/margin-vs-stiffness.yaml --out out/margin-vs-stiffness
# 18 rows, about 13 runs each. Below about 300 N/m the 10 N target needs more than the 0.05 m
# fault bound of penetration, so those rows report status failed.
base: ../scenarios/huang2003-fuzzy.yaml
set:
  simulation.duration: 4.06  # the pulse ends at 2.06 s; 2 s to settle, as contact_margin
axes:
  - key: controller.type
    values: [impedance, fuzzy_unidirectional]
    with: {impedance: {base: ../scenarios/huang2003-impedance.yaml}}
  - {key: contact.stiffness, log_range: [1.0e2, 1.0e6, 9]}
  - key: disturbances[0].magnitude
    bisect: {low: 0.0, high: 64.0, tolerance: 0.05, until: "separations > 0"}
