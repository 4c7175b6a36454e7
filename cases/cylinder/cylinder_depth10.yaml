# A truncated vertical cylinder (radius 1 m, draft 0.5 m) in 10 m of water (docs/references.md
# section 2): heave added mass and damping against the matched-eigenfunction solution at
# K = omega^2 / g = 0.2, 0.5, 1 and 2 (omega = 1.40, 2.21, 3.13, 4.43 rad/s).
job: hydro
title: truncated cylinder, depth 10 m
body:
  name: cylinder
  # 60 panels round, 8 down the side, 12 rings on the bottom, graded towards the corner: 1200.
  mesh: {generator: cylinder, radius: 1.0, draft: 0.5, panels: [60, 8, 12], graded: true}
  centre_of_gravity: [0, 0, -0.25]
environment:
  density: 1025
  gravity: 9.81
  depth: 10
frequencies: {min: 1.4007, max: 4.4294, count: 12}   # rad/s
headings: {min: 0, max: 90, count: 2}                # degrees, direction of travel from +x
output:
  # The wave field on the free surface 5 m up-wave, down-wave and abeam (hydro.h5,
  # /body1/shipslosh_field: on z = 0 the elevation per unit incident amplitude).
  field_points:
    - {x: -5, y: 0}
    - {x: 5, y: 0}
    - {x: 0, y: 5}
