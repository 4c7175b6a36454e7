# The 320 m VLCC of the study (docs/references.md §4; KVLCC2 main dimensions: Lpp 320 m,
# B 58 m, T 20.8 m, Cb 0.8098, midship coefficient 0.998) as a parametric hull. Loaded
# condition: the cargo (80 % filling) is inside these mass properties as a rigid mass; the `run`
# job takes the computed tanks' liquid back out (docs/coupling.md).
job: hydro
title: VLCC, 320 m, parametric hull with the KVLCC2 main dimensions
body:
  name: vlcc
  mesh:
    generator: ship
    length: 320.0
    breadth: 58.0
    draft: 20.8
    block_coefficient: 0.8098
    midship_coefficient: 0.998
    panels: [28, 9]
  centre_of_gravity: [0, 0, -2.8]          # KG 18.0 m
  radii_of_gyration: [20.3, 80.0, 80.0]    # 0.35 B, 0.25 L, 0.25 L
# Up to 0.78 rad/s: the first irregular frequency of this hull is near 0.81 rad/s.
frequencies: {min: 0.04, max: 0.78, count: 38}
headings: {min: 90, max: 180, count: 3}
output:
  roll_damping: 0.025
  irf_duration: 100
