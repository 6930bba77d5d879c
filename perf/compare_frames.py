#!/usr/bin/python3
"""Compares two mpsk frames of the same deck (e.g. CUDA against OpenMP): particles are matched by
index, which both backends keep (same seed, same deterministic reordering).

    perf/compare_frames.py A.h5 B.h5

Prints the largest position, velocity and pressure differences, relative to l0, the largest
speed and the largest pressure. Needs Debian's python3-h5py; run with /usr/bin/python3.
"""
import sys

try:
    import h5py
    import numpy as np
except ImportError:
    sys.exit("needs h5py and numpy from Debian; run with /usr/bin/python3")

if len(sys.argv) != 3:
    sys.exit(__doc__)
with h5py.File(sys.argv[1]) as a, h5py.File(sys.argv[2]) as b:
    if a["type"].shape != b["type"].shape or (a["type"][:] != b["type"][:]).any():
        sys.exit("the frames hold different particles")
    l0 = a.attrs["l0"]
    dx = np.abs(a["position"][:] - b["position"][:]).max()
    du = np.abs(a["velocity"][:] - b["velocity"][:]).max()
    dp = np.abs(a["pressure"][:] - b["pressure"][:]).max()
    umax = np.abs(a["velocity"][:]).max()
    pmax = np.abs(a["pressure"][:]).max()
    print("t = %g / %g s, step %d / %d" % (a.attrs["time"], b.attrs["time"], a.attrs["step"], b.attrs["step"]))
    print("max |dx| = %.3g l0, max |du| = %.3g (of %.3g m/s), max |dp| = %.3g Pa (of %.3g Pa)" % (dx / l0, du, umax, dp, pmax))
