# The anti-roll-tank study (docs/references.md §4): a modified S175 in regular beam seas,
# A/L = 0.005, with a passive free-surface tank across the beam at 50 % filling whose first mode
# is tuned near the ship's roll natural frequency (w sqrt(L/g) ~ 1.5); linear roll damping 2.5 %
# of critical. Each wave frequency runs twice: tank liquid frozen (the ship "without the tank",
# same displacement and KG) and tank computed and coupled. The README's main command runs this.
job: run
title: modified S175 with a passive anti-roll tank, beam seas
ship:
  hydro_case: hull.yaml
  roll_damping: 0.025
waves:
  type: regular
  amplitude: 0.875                               # A/L = 0.005
  frequencies: {min: 0.2368, max: 0.4736, count: 11}   # w sqrt(L/g) = 1.0 .. 2.0
  heading: 90                                    # beam seas
  ramp_time: 60
tanks:
  - name: art
    length: 10.0                                 # along the ship
    breadth: 40.0                                # across the beam
    height: 4.2
    position: [0, 0, 2.0]                        # centre of the tank bottom, ship frame
    filling: 0.5                                 # first mode 0.355 rad/s, w sqrt(L/g) = 1.50
    cells: [1, 60, 12]
liquid:
  density: 1000
modes: [frozen, coupled]
solver:
  end_time: 600
  dt: 0.1                                        # coupling (ship) step
  max_dt: 0.05                                   # tank sub-steps
output:
  interval: 0.5
  steady_periods: 5
  snapshot_interval: 200
