# A 3-D cargo tank (8 m x 6 m x 4 m, 60 % full) with a swash bulkhead at mid-length, in combined
# sway and pitch near the first longitudinal mode. The bulkhead is a plate normal to x with a
# gap at the bottom and two openings; it carries pressure load like the walls.
title: 3-D tank with a swash bulkhead, sway and pitch
tank:
  name: cargo
  length: 8.0
  breadth: 6.0
  height: 4.0
  position: [0, 0, -2.0]
  filling: 0.6
  cells: [32, 24, 16]
  members:
    - name: swash_bulkhead
      normal: x
      at: 0.0
      z: [0.25, 4.0]
      openings:
        - {y: [-2.0, -1.0], z: [1.0, 2.0]}
        - {y: [1.0, 2.0], z: [1.0, 2.0]}
  wave_probes:
    - {name: aft_wall, x: -3.9, y: 0}
    - {name: fore_wall, x: 3.9, y: 0}
    - {name: port_wall, x: 2.0, y: 2.9}
  pressure_probes:
    - {name: fore_bottom_corner, position: [3.9, 2.9, 0.1]}
motion:
  harmonics:
    - {dof: pitch, amplitude: 0.03, frequency: 1.70}
    - {dof: sway, amplitude: 0.2, frequency: 1.9, phase: 0.5}
  ramp_time: 4.0
solver:
  end_time: 20
  max_dt: 0.02
output:
  interval: 0.05
  snapshot_interval: 2.0
