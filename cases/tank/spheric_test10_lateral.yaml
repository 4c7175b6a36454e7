# SPHERIC benchmark Test 10 (Souto-Iglesias et al.; Botia-Vera et al. 2010), water, lateral
# impact: a 900 x 508 mm tank (62 mm thick: 2-D here), water 93 mm deep, rolled +-4 degrees
# about the centre of its bottom at the first natural period of the layer, 1.919 s
# (omega_1 = sqrt(g k tanh kh), k = pi / 0.9 m). The experiments' first impact at the sensor on
# the wall at the still-water level reads 37 +- 7 mbar (mean +- 1 sigma over about 100 repeats).
# Sensors of 5.5 mm height at that level on both walls, sampled as 8 kHz means; 3.6 s covers
# the first impact on each wall. `tools/impact OUT/results.h5` gives the first
# impact's arrival, peak and impulse (README.md; docs/validation.md, "Impact pressure").
# About 12 minutes on 2 cores at this grid (1 mm).
title: SPHERIC Test 10, water, lateral impact
tank:
  name: tank
  length: 0.062
  breadth: 0.9
  height: 0.508
  filling: 0.183070866141732   # 93 mm
  cells: [1, 900, 508]
  pressure_probes:
    - {name: starboard_sensor, position: [0, -0.45, 0.093], size: [0.062, 0.0055]}
    - {name: port_sensor, position: [0, 0.45, 0.093], size: [0.062, 0.0055]}
motion:
  center: [0, 0, 0]            # the centre of the tank bottom
  harmonics:
    - {dof: roll, amplitude: 0.0698131700798, frequency: 3.27420}   # 4 deg, 2 pi / 1.919 s
solver:
  end_time: 3.6
  max_dt: 0.000125
output:
  interval: 0.005
  probe_interval: 0.000125
  probe_sampling: mean
