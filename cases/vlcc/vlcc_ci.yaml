# The VLCC study (docs/references.md §4): 320 m VLCC at zero speed in JONSWAP seas, Hs 7.5 m,
# Tp 15 s, 17 cargo tanks at 80 % filling (5 centre tanks with transverse webs, 5 pairs of wing
# tanks with swash bulkheads at mid-length, 2 slop tanks), crude oil of 850 kg/m^3 (cargo about
# 2.6 times the dry ship's mass). Heave, roll and pitch with the cargo frozen and coupled.
# Reduced resolution and duration for CI (the same physics on coarse tank grids).
job: run
title: VLCC in JONSWAP seas, 17 tanks at 80 % filling (CI size)
ship:
  hydro_case: hull.yaml
  roll_damping: 0.025
  station_keeping_period: 300   # soft springs on surge, sway and yaw (vlcc.yaml)
waves:
  type: jonswap
  hs: 7.5
  tp: 15.0
  gamma: 3.3
  heading: 150
  components: 200
  omega_min: 0.2
  omega_max: 0.75        # the database stops below the hull's first irregular frequency
  seed: 1
  ramp_time: 60
liquid:
  density: 850
tanks:
  - name: c1
    length: 46.0
    breadth: 26.0
    height: 27.0
    position: [-96.0, 0.0, -17.8]
    filling: 0.8
    cells: [8, 6, 8]
    members:
      - {name: web0, normal: x, at: -11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web1, normal: x, at: +0.00, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web2, normal: x, at: +11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
  - name: w1p
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [-96.0, 20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: w1s
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [-96.0, -20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: c2
    length: 46.0
    breadth: 26.0
    height: 27.0
    position: [-48.0, 0.0, -17.8]
    filling: 0.8
    cells: [8, 6, 8]
    members:
      - {name: web0, normal: x, at: -11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web1, normal: x, at: +0.00, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web2, normal: x, at: +11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
  - name: w2p
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [-48.0, 20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: w2s
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [-48.0, -20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: c3
    length: 46.0
    breadth: 26.0
    height: 27.0
    position: [0.0, 0.0, -17.8]
    filling: 0.8
    cells: [8, 6, 8]
    members:
      - {name: web0, normal: x, at: -11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web1, normal: x, at: +0.00, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web2, normal: x, at: +11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
  - name: w3p
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [0.0, 20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: w3s
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [0.0, -20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: c4
    length: 46.0
    breadth: 26.0
    height: 27.0
    position: [48.0, 0.0, -17.8]
    filling: 0.8
    cells: [8, 6, 8]
    members:
      - {name: web0, normal: x, at: -11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web1, normal: x, at: +0.00, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web2, normal: x, at: +11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
  - name: w4p
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [48.0, 20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: w4s
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [48.0, -20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: c5
    length: 46.0
    breadth: 26.0
    height: 27.0
    position: [96.0, 0.0, -17.8]
    filling: 0.8
    cells: [8, 6, 8]
    members:
      - {name: web0, normal: x, at: -11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web1, normal: x, at: +0.00, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
      - {name: web2, normal: x, at: +11.50, openings: [{y: [-10.5, 10.5], z: [3.0, 24.0]}]}
  - name: w5p
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [96.0, 20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: w5s
    length: 46.0
    breadth: 14.0
    height: 27.0
    position: [96.0, -20.5, -17.8]
    filling: 0.8
    cells: [8, 4, 8]
    members:
      - {name: swash, normal: x, at: 0.0, openings: [{z: [0.0, 4.0]}, {y: [-4.0, 4.0], z: [10.0, 18.0]}]}
  - name: slop_p
    length: 6.0
    breadth: 18.0
    height: 27.0
    position: [-126.0, 10.0, -17.8]
    filling: 0.8
    cells: [2, 4, 8]
  - name: slop_s
    length: 6.0
    breadth: 18.0
    height: 27.0
    position: [-126.0, -10.0, -17.8]
    filling: 0.8
    cells: [2, 4, 8]
modes: [frozen, coupled]
solver:
  end_time: 300
  dt: 0.1
  max_dt: 0.1
output:
  interval: 0.5
  snapshot_interval: 100
