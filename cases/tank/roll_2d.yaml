# Forced roll of a 2-D tank about the centre of its still free surface, below resonance
# (docs/references.md §1, modal form). l = 1.0 m, h = 0.3 m, theta = 0.002 sin(sigma t),
# sigma = 0.6 omega_1 = 2.858 rad/s. The moment about O (/tanks/tank/moment, x component)
# follows the modal solution within 1 % over the first periods (tests/kernels/slosh/test_forced_sway.cpp).
title: forced roll below resonance, 2-D tank
tank:
  name: tank
  length: 0.1
  breadth: 1.0
  height: 0.6
  filling: 0.5
  cells: [1, 100, 60]
  wave_probes:
    - {name: wall_left, y: -0.49}
    - {name: wall_right, y: 0.49}
motion:
  center: [0, 0, 0.3]     # O: the centre of the still free surface (tank bottom at z = 0)
  harmonics:
    - {dof: roll, amplitude: 0.002, frequency: 2.85828}
solver:
  end_time: 8
  max_dt: 0.005
output:
  interval: 0.005
  snapshot_interval: 1.0
