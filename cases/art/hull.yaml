# The anti-roll-tank study's hull (docs/references.md §4): a modified S175 with B/L = 0.288 and
# T/L = 0.084, as a parametric hull (docs/case-format.md, generator: ship). The mass properties
# are the loaded ship's, the tank's liquid included as a frozen (rigid) mass; the `run` job takes
# the computed tanks' liquid back out (docs/coupling.md).
job: hydro
title: modified S175, B/L = 0.288, T/L = 0.084
body:
  name: s175m
  mesh:
    generator: ship
    length: 175.0
    breadth: 50.4           # B/L = 0.288
    draft: 14.7             # T/L = 0.084
    block_coefficient: 0.57
    midship_coefficient: 0.97
    panels: [24, 8]         # along the length, round each half-section
  centre_of_gravity: [0, 0, -3.3]      # loaded KG: roll natural frequency w sqrt(L/g) ~ 1.5
  radii_of_gyration: [17.64, 43.75, 43.75]   # 0.35 B, 0.25 L, 0.25 L
frequencies: {min: 0.05, max: 0.85, count: 33}
headings: {min: 90, max: 90, count: 1}
output:
  roll_damping: 0.025
  irf_duration: 80
