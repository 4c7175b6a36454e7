#!/usr/bin/python3
"""Reads the file test_hdf5_roundtrip.cpp wrote, with h5py, and checks values and units."""
import sys

import h5py
import numpy as np


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


with h5py.File(sys.argv[1], "r") as f:
    t = f["time"][:]
    force = f["tanks/a/force"][:]
    assert t.shape == (1000,), t.shape
    assert force.shape == (1000, 3), force.shape
    assert np.allclose(t, 0.01 * np.arange(1000), rtol=0, atol=1e-15)
    assert np.array_equal(force[:, 1], -2.0 * np.arange(1000))
    assert text(f["time"].attrs["units"]) == "s"
    assert text(f["tanks/a/force"].attrs["units"]) == "N"
    assert text(f.attrs["job"]) == "tank"
    assert "length" in text(f.attrs["case"])
    frac = f["tanks/a/snapshots/0/fraction"][:]
    assert frac.shape == (1, 2, 3) and frac[0, 1, 2] == 6.0
print("h5py round trip: ok")
