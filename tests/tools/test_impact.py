#!/usr/bin/python3
"""tools/impact on a synthetic probe record whose answers are known exactly.

At 8 kHz: a base of 10 mbar, a trapezoidal impact rising from 10 to 60 mbar over 1 ms, holding
60 mbar for 3 ms and falling back over 1 ms, starting at t = 0.5 s, and a single 400 mbar sample
(one sub-step's impulse) 10 ms later. Over 17 samples (2.125 ms) the running mean's largest value
is the plateau's 60 mbar, the arrival is the first mean at or above 20 mbar, the impulse is the
exact sum of the samples over the window, and the raw maximum is the spike.
Then an ensemble of four such records without the spike, plateaus of 50, 60, 70 and 15 mbar:
with --before, the last reaches no threshold and counts with its 15 mbar; the ensemble's mean,
sample standard deviation and the arrivals' and impulses' means are those of the rows.
Usage: test_impact.py TOOLS_IMPACT WORK_DIR
"""
import subprocess
import sys

import h5py
import numpy as np

tool, work = sys.argv[1], sys.argv[2]
step = 1.25e-4
t = np.arange(0, 1.0 + step / 2, step)
start = 0.5
width = 17


def record(path, plateau, spike):
    """A record of `plateau` Pa over a base of 1000 Pa, and a 40 kPa sample if `spike`."""
    p = np.full_like(t, 1000.0)
    rise = (t >= start) & (t < start + 1e-3)
    p[rise] = 1000.0 + (plateau - 1000.0) * (t[rise] - start) / 1e-3
    p[(t >= start + 1e-3) & (t <= start + 4e-3)] = plateau
    fall = (t > start + 4e-3) & (t <= start + 5e-3)
    p[fall] = plateau - (plateau - 1000.0) * (t[fall] - start - 4e-3) / 1e-3
    if spike:
        p[int(round((start + 0.010) / step))] = 40000.0
    with h5py.File(path, "w") as f:
        f["probe_time"] = t
        f["time"] = t[::80]
        d = f.create_dataset("tanks/tank/probes/wall", data=p)
        d.attrs["units"] = np.bytes_("Pa")
        w = f.create_dataset("tanks/tank/probes/level", data=np.zeros_like(t))
        w.attrs["units"] = np.bytes_("m")
    return p


def expected(p):
    """Arrival and impulse as the docstring defines them (None if no mean reaches 20 mbar)."""
    mean = np.convolve(p, np.ones(width), "same") / np.convolve(np.ones_like(p), np.ones(width),
                                                                "same")
    above = np.nonzero(mean >= 2000.0)[0]
    if len(above) == 0:
        return None, None
    arrival = t[above[0]]
    inside = (t >= arrival) & (t <= arrival + 0.06)
    return arrival, p[inside].sum() * step


failed = []
path = f"{work}/impact_synthetic.h5"
p = record(path, 6000.0, True)
out = subprocess.run([tool, path], capture_output=True, text=True, check=True).stdout
print(out)
rows = [line.split() for line in out.splitlines() if line.startswith("tank/")]
assert len(rows) == 1, "one pressure probe, the wave probe skipped"
name, arrival, peak, at, impulse, raw = rows[0]
expected_arrival, expected_impulse = expected(p)
checks = [
    (name == "tank/wall", "the probe's name"),
    (abs(float(arrival) - expected_arrival) < 1e-4, "arrival"),
    (abs(float(peak) - 60.0) < 0.05, "the plateau's mean, not the spike"),
    (start + 1e-3 <= float(at) <= start + 4e-3, "the peak on the plateau"),
    (abs(float(impulse) - expected_impulse) < 5e-4, "the impulse over the window"),
    (abs(float(raw) - 400.0) < 0.05, "the raw maximum is the spike"),
]

plateaus = [5000.0, 6000.0, 7000.0, 1500.0]
paths = [f"{work}/impact_ensemble_{n}.h5" for n in range(len(plateaus))]
answers = [expected(record(path, plateau, False)) for path, plateau in zip(paths, plateaus)]
out = subprocess.run([tool, *paths, "--before", "0.8"], capture_output=True, text=True,
                     check=True).stdout
print(out)
summary = out[out.index("ensemble of"):].splitlines()
row = [line for line in summary if line.startswith("tank/wall")]
assert len(row) == 1, "one ensemble row"
fields = row[0].replace("(", " ").replace(")", " ").replace("+-", " ").split()
# tank/wall runs hit peak sd se arrival sd impulse sd
runs, hit = int(fields[1]), int(fields[2])
peak_mean, peak_sd, peak_se = map(float, fields[3:6])
arrival_mean, impulse_mean = float(fields[6]), float(fields[8])
mbar = np.array(plateaus) / 100
reached = [a for a in answers if a[0] is not None]
checks += [
    (runs == 4 and hit == 3, "four runs, three over the threshold"),
    (abs(peak_mean - mbar.mean()) < 0.05, "the ensemble's mean peak, the short one included"),
    (abs(peak_sd - mbar.std(ddof=1)) < 0.05, "the peaks' sample standard deviation"),
    (abs(peak_se - mbar.std(ddof=1) / 2) < 0.05, "the standard error of the mean"),
    (abs(arrival_mean - np.mean([a for a, _ in reached])) < 1e-4, "the mean arrival"),
    (abs(impulse_mean - np.mean([i for _, i in reached])) < 0.05, "the mean impulse"),
]
failed = [what for ok, what in checks if not ok]
if failed:
    sys.exit("tools/impact: wrong " + ", ".join(failed))
