# A membrane LNG tank's section (OpenFOAM's sloshingTank3D: 40 m across, 30 m high, 45-degree
# chamfers of 5 m low and 10 m high) as a 2-D tank, 30 % full, rolled +-3 degrees about the
# centre of its bottom at its first natural period: 9.212 s by finite elements on the exact
# section (omega_1 = 0.68208 rad/s; a rectangle of the same breadth and depth: 9.17 s). The
# chamfers are cut cells, not a staircase (docs/architecture.md, "Cut cells"; cases/tank/README.md).
title: LNG tank section with chamfers, 30 % filling, roll at the first mode
tank:
  name: lng
  length: 1.0
  breadth: 40.0
  height: 30.0
  chamfers:
    lower: {width: 5.0, height: 5.0}
    upper: {width: 10.0, height: 10.0}
  filling: 0.3
  cells: [1, 160, 120]
  wave_probes:
    - {name: starboard, y: -17.0}
    - {name: port, y: 17.0}
  pressure_probes:
    - {name: port_wall, position: [0, 20.0, 9.0], size: [1.0, 1.0]}
    - {name: roof, position: [0, 0, 30.0], size: [1.0, 1.0]}
motion:
  center: [0, 0, 0]            # the centre of the tank bottom
  harmonics:
    - {dof: roll, amplitude: 0.0523598775598, frequency: 0.68208}   # 3 deg
solver:
  end_time: 60.0
output:
  interval: 0.1
