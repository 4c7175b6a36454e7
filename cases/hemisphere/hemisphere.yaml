# A floating hemisphere of radius 1 m in deep water (Hulme 1982; docs/references.md §2):
# added mass, damping, excitation, impulse response and RAOs over ka = omega^2 a / g from 0.1 to 2.
job: hydro
title: floating hemisphere, deep water
body:
  name: hemisphere
  mesh: {generator: hemisphere, radius: 1.0, divisions: 12}   # 432 panels, cubed-sphere layout
  centre_of_gravity: [0, 0, -0.375]    # the centroid of the half ball, 3R/8 below the waterline
  radii_of_gyration: [0.6, 0.6, 0.6]
environment:
  density: 1025
  gravity: 9.81
  depth: infinite
frequencies: {min: 0.99, max: 4.43, count: 12}   # rad/s
headings: {min: 0, max: 90, count: 2}            # degrees, direction of travel from +x
output:
  roll_damping: 0.0
