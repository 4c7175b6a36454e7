"""Wall elevations of the interFoam sway run from its two volFieldValue outputs.

Usage: interfoam_elevation.py CASE_DIR DEPTH BAND_WIDTH THICKNESS > elevation.csv
Each band's water volume over its plan area is the mean surface height over the band; minus the
depth, the elevation. Prints CSV: t, left, right (m).
"""
import glob
import sys

import numpy as np


def band(case, name):
    files = sorted(glob.glob(f"{case}/postProcessing/{name}/*/volFieldValue.dat"))
    if not files:
        sys.exit(f"interfoam_elevation: no postProcessing/{name}/*/volFieldValue.dat in {case}")
    return np.loadtxt(files[0], comments="#")


def main():
    case, depth, width, thickness = sys.argv[1], *map(float, sys.argv[2:5])
    left, right = band(case, "left"), band(case, "right")
    n = min(len(left), len(right))
    if n < 2 or not np.allclose(left[:n, 0], right[:n, 0]):
        sys.exit("interfoam_elevation: the two bands' time columns differ")
    print("t,left,right")
    for (t, vl), (_, vr) in zip(left[:n], right[:n]):
        print(f"{t:.9g},{vl / (width * thickness) - depth:.9e},{vr / (width * thickness) - depth:.9e}")


if __name__ == "__main__":
    main()
