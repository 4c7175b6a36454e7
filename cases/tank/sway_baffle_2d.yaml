# The default sway case with a bottom-mounted vertical baffle at mid-breadth, 60 % of the depth
# high: the baffle damps and detunes the first mode (compare the wall elevations with sway_2d).
title: forced sway below resonance, 2-D tank with a vertical baffle
tank:
  name: tank
  length: 0.1
  breadth: 1.0
  height: 0.6
  filling: 0.5
  cells: [1, 100, 60]
  members:
    - {name: centre_baffle, normal: y, at: 0.0, z: [0.0, 0.18]}
  wave_probes:
    - {name: wall_left, y: -0.49}
    - {name: wall_right, y: 0.49}
motion:
  harmonics:
    - {dof: sway, amplitude: 0.005, frequency: 4.52561, phase: 0}
solver:
  end_time: 10
  max_dt: 0.005
output:
  interval: 0.01
  snapshot_interval: 0.5
