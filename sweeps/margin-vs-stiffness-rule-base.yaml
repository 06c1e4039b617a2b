# Contact-retention margin of the paper's two controllers and of a rule base declared in a
# scenario file (scenarios/rule-base-force-aware.yaml: stiffens and damps when the force falls
# below f_min) against the contact stiffness: for each controller and stiffness (1e3 to 1e6 N/m,
# 7 log-spaced values), the smallest outward pulse (at 2 s, 0.06 s long, as in the paper) that
# opens the contact, found by bisection to 0.05 N.
#   fuzzyforce sweep sweeps/margin-vs-stiffness-rule-base.yaml --out out/margin-rule-base --jobs 2
# 21 rows, about 11 runs each.
base: ../scenarios/huang2003-fuzzy.yaml
set:
  simulation.duration: 4.06  # the pulse ends at 2.06 s; 2 s to settle, as contact_margin
axes:
  - key: controller.type
    values: [impedance, fuzzy_unidirectional, fuzzy_rule_base]
    with:
      impedance: {base: ../scenarios/huang2003-impedance.yaml}
      fuzzy_rule_base: {base: ../scenarios/rule-base-force-aware.yaml}
  - {key: contact.stiffness, log_range: [1.0e3, 1.0e6, 7]}
  - key: disturbances[0].magnitude
    bisect: {low: 0.0, high: 64.0, tolerance: 0.05, until: "separations > 0"}
