# Contact-retention margin of both paper controllers against the direction of the pulse, 0 to
# 360 degrees around the outward normal (0: outward_normal, 90: tangent, 180: inward_normal),
# every 15 degrees: the smallest magnitude that opens the contact, by bisection to 0.05 N.
# Directions that never open it up to 200 N report status not_bracketed (an empty margin).
#   fuzzyforce sweep sweeps/margin-vs-direction.yaml --out out/margin-vs-direction
base: ../scenarios/huang2003-fuzzy.yaml
set:
  simulation.duration: 4.06  # the pulse ends at 2.06 s; 2 s to settle, as contact_margin
  disturbances[0].direction: normal_angle  # f~ = magnitude (cos(angle) n + sin(angle) t)
axes:
  - key: controller.type
    values: [impedance, fuzzy_unidirectional]
    with: {impedance: {base: ../scenarios/huang2003-impedance.yaml}}
  - {key: "disturbances[0].angle", range: [0.0, 360.0, 25]}
  - key: disturbances[0].magnitude
    bisect: {low: 0.0, high: 200.0, tolerance: 0.05, until: "separations > 0"}
