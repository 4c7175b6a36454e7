# Forced sway of a 2-D rectangular tank below resonance (Faltinsen 1978; docs/references.md §1).
# l = 1.0 m, h = 0.3 m (50 % of 0.6 m), a = 0.005 m, sigma = 0.95 omega_1, omega_1 = 4.7638 rad/s.
# The same job as the interFoam run in docs/references.md, so the two can be compared on this machine.
title: forced sway below resonance, 2-D tank
tank:
  name: tank
  length: 0.1          # x [m]: one cell, the tank is 2-D in y-z
  breadth: 1.0         # y [m], the excited direction
  height: 0.6          # z [m]
  filling: 0.5         # h = 0.3 m
  cells: [1, 100, 60]
  wave_probes:
    - {name: wall_left, y: -0.49}    # 0.01 m from the wall at y = -l/2
    - {name: wall_right, y: 0.49}
    - {name: centre, y: 0.0}
  pressure_probes:
    - {name: bottom_left, position: [0, -0.495, 0.005]}
fluid:
  density: 1000
  gravity: 9.81
motion:
  harmonics:
    - {dof: sway, amplitude: 0.005, frequency: 4.52561, phase: 0}
solver:
  end_time: 10
  cfl: 0.3
  max_dt: 0.01         # the step is second order: 5 ms gives the same error (0.73 %)
  pressure_tolerance: 1.0e-10
output:
  interval: 0.01
  snapshot_interval: 0.5
