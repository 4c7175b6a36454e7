# A membrane LNG carrier of about 174 000 m^3 (Lpp 285 m, B 46.4 m, design draught 11.5 m,
# Cb 0.76) as a parametric hull, loaded: the cargo of every tank is inside these mass properties
# as a rigid mass; the `run` job takes the computed tank's liquid back out (docs/coupling.md).
job: hydro
title: LNG carrier, 285 m, parametric hull
body:
  name: lngc
  mesh:
    generator: ship
    length: 285.0
    breadth: 46.4
    draft: 11.5
    block_coefficient: 0.76
    midship_coefficient: 0.99
    panels: [26, 8]
  centre_of_gravity: [0, 0, 3.0]           # KG 14.5 m: GM 2.97 m
  radii_of_gyration: [16.2, 71.0, 71.0]    # 0.35 B, 0.25 L, 0.25 L
# Up to 0.95 rad/s: a box of this breadth and draught has its first irregular frequency near
# 1.0 rad/s.
frequencies: {min: 0.05, max: 0.95, count: 37}
headings: {min: 90, max: 180, count: 3}
output:
  roll_damping: 0.025
  irf_duration: 100
