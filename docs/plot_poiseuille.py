#!/usr/bin/python3
"""Velocity profiles of the Poiseuille start-up (inputs/analytic/poiseuille_2d.toml) against the
exact series, at a few times, for one or more runs.

    docs/plot_poiseuille.py OUT.png LABEL=results/poiseuille_2d [LABEL=...]

Needs Debian's python3-matplotlib and python3-h5py; run with /usr/bin/python3.
"""
import glob
import os
import sys

try:
    import h5py
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("needs matplotlib and h5py: apt-get install python3-matplotlib python3-h5py")

H = 0.01  # the deck's channel height
TIMES = [0.01, 0.02, 0.2]

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "perf"))
from accuracy_cost import poiseuille_exact as exact  # noqa: E402  the deck's exact series


def frame_at(directory, t):
    best = None
    for path in glob.glob(os.path.join(directory, "frame_*.h5")):
        with h5py.File(path, "r") as f:
            ft = float(f.attrs["time"])
            if best is None or abs(ft - t) < abs(best[0] - t):
                best = (ft, path)
    return best


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    y = np.linspace(0, H, 101)
    markers = "os^vD"
    for k, t in enumerate(TIMES):
        ax.plot(1e3 * exact(y, t), 1e3 * y, "k-", lw=0.8, label="exact" if k == 0 else None)
    for m, arg in enumerate(sys.argv[2:]):
        label, directory = arg.split("=", 1)
        for k, t in enumerate(TIMES):
            ft, path = frame_at(directory, t)
            with h5py.File(path, "r") as f:
                fluid = np.array(f["type"]) == 0
                x = np.array(f["position"])[fluid]
                u = np.array(f["velocity"])[fluid]
            dim = x.shape[1]
            # One point per particle layer: the mean over the layer.
            layers = np.round(x[:, dim - 1] / 1e-5).astype(int)
            ys, us = [], []
            for key in np.unique(layers):
                sel = layers == key
                ys.append(x[sel, dim - 1].mean())
                us.append(u[sel, 0].mean())
            ax.plot(1e3 * np.array(us), 1e3 * np.array(ys), markers[m % len(markers)], ms=3.5,
                    mfc="none", color=f"C{m}", label=label if k == 0 else None)
            if m == 0:
                yk = H * (0.5 + 0.1 * k)
                ax.annotate(f"t = {ft:g} s", (1e3 * exact(yk, ft), 1e3 * yk), fontsize=7,
                            xytext=(4, 0), textcoords="offset points")
    ax.set_xlabel("u_x [mm/s]")
    ax.set_ylabel("y [mm]")
    ax.set_title("Poiseuille start-up, H = 10 mm: particles (layer means) and the exact series",
                 fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=130)
    print(f"wrote {sys.argv[1]}")


if __name__ == "__main__":
    main()
