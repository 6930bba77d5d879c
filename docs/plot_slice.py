#!/usr/bin/python3
"""A slab through a 3D frame (|y - y0| < l0), fluid coloured by speed or pressure.

    docs/plot_slice.py FRAME.h5 OUT.png [--y0 0.0125] [--field speed|pressure] [--slab SLAB.h5]

--slab also writes the slab's particles as a frame of their own (same datasets and attributes),
small enough to carry back from the GPU machine and plot again here.

Needs Debian's python3-h5py and python3-matplotlib; run with /usr/bin/python3.
"""
import argparse
import sys

try:
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:
    sys.exit("needs h5py, numpy and matplotlib from Debian; run with /usr/bin/python3")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frame")
    ap.add_argument("out")
    ap.add_argument("--y0", type=float, default=None, help="slice position (default: centre)")
    ap.add_argument("--field", choices=["speed", "pressure"], default="speed")
    ap.add_argument("--slab", default=None, help="write the slab's particles to this HDF5 file")
    a = ap.parse_args()
    with h5py.File(a.frame) as f:
        x, v, p, t = f["position"][:], f["velocity"][:], f["pressure"][:], f["type"][:]
        n = f["number_density"][:]
        l0, time, dim, step = f.attrs["l0"], f.attrs["time"], f.attrs["dim"], f.attrs["step"]
    if dim != 3:
        sys.exit("a 3D frame is expected")
    y0 = a.y0 if a.y0 is not None else 0.5 * (x[:, 1].min() + x[:, 1].max())
    y0 = x[np.argmin(np.abs(x[:, 1] - y0)), 1]  # snap to the nearest particle plane
    s = np.abs(x[:, 1] - y0) < l0  # two particle planes: disordered fluid leaves gaps in one
    fluid, solid = s & (t == 0), s & (t != 0)
    if a.slab:
        with h5py.File(a.slab, "w") as f:
            for name, data in [("position", x), ("velocity", v), ("pressure", p),
                               ("number_density", n), ("type", t)]:
                f[name] = data[s]
            f.attrs.update(time=time, step=step, dim=dim, l0=l0)
    value = np.linalg.norm(v, axis=1) if a.field == "speed" else p
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.scatter(1e3 * x[solid, 0], 1e3 * x[solid, 2], s=2, c="0.6")
    sc = ax.scatter(1e3 * x[fluid, 0], 1e3 * x[fluid, 2], s=3, c=value[fluid], cmap="viridis")
    fig.colorbar(sc, ax=ax, label="speed (m/s)" if a.field == "speed" else "pressure (Pa)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title("t = %.1f ms, slice y = %.2f mm" % (1e3 * time, 1e3 * y0))
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
