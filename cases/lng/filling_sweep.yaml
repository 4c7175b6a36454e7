# The LNG tank of lng.yaml over fillings from 10 % to 90 % of its height, coupled: the largest
# pressure at each wall and roof sensor by filling (OUT/sweep.h5, /sweep/results/pressure_max;
# `tools/plot OUT/sweep.h5` draws it), the operators' picture of which fillings to bar.
#   build/openmp/src/shipslosh sweep cases/lng/filling_sweep.yaml --out out/lng_filling
job: sweep
title: LNG tank filling sweep in beam seas
case: lng.yaml
combine: grid
parameters:
  - {key: tanks.0.filling, values: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]}
  - {key: modes, values: [coupled]}
