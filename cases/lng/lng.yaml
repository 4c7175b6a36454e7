# One cargo tank of the LNG carrier (hull.yaml) computed in beam seas, the others frozen in the
# loaded ship's mass. The tank is No. 3 amidships with OpenFOAM's sloshingTank3D section (40 m
# across, 30 m high, 45-degree chamfers of 5 m low and 10 m high), 40 m long, on a 2.5 m double
# bottom, as a 2-D section (the motions that excite it are sway, heave and roll; a prismatic
# tank's section is the same along x). JONSWAP Hs 6 m, Tp 12 s, gamma 3.3, 20 minutes after the
# ramp; the ship's roll period is about 20 s, the tank's first natural period 9.2 s at 30 %
# filling, 13.5 s at 10 %. filling_sweep.yaml runs it over fillings.
job: run
title: LNG carrier in beam seas, No. 3 tank computed
ship:
  hydro_case: hull.yaml
  roll_damping: 0.025
  station_keeping_period: 300      # zero speed: soft springs hold the mean position and heading
waves:
  type: jonswap
  hs: 6.0
  tp: 12.0
  gamma: 3.3
  heading: 90
  components: 200
  omega_min: 0.25
  omega_max: 0.95
  seed: 1
  ramp_time: 60
liquid:
  density: 470                     # LNG
tanks:
  - name: no3
    length: 40.0
    breadth: 40.0
    height: 30.0
    chamfers:
      lower: {width: 5.0, height: 5.0}
      upper: {width: 10.0, height: 10.0}
    position: [0.0, 0.0, -9.0]
    filling: 0.3
    cells: [1, 80, 60]
    wave_probes:
      - {name: starboard, y: -17.0}
      - {name: port, y: 17.0}
    # A 1 m sensor every 3 m up the port wall's flat part (5-20 m), and on the roof at the
    # centre and beside the upper chamfer.
    pressure_probes:
      - {name: wall_06, position: [0, 20.0, 6.0], size: [1.0, 1.0]}
      - {name: wall_09, position: [0, 20.0, 9.0], size: [1.0, 1.0]}
      - {name: wall_12, position: [0, 20.0, 12.0], size: [1.0, 1.0]}
      - {name: wall_15, position: [0, 20.0, 15.0], size: [1.0, 1.0]}
      - {name: wall_18, position: [0, 20.0, 18.0], size: [1.0, 1.0]}
      - {name: roof_centre, position: [0, 0.0, 30.0], size: [1.0, 1.0]}
      - {name: roof_port, position: [0, 9.0, 30.0], size: [1.0, 1.0]}
modes: [frozen, coupled]
solver:
  end_time: 1260.0
  dt: 0.05
output:
  interval: 0.1
  probe_sampling: mean
