#!/usr/bin/python3
"""Crater depth against time from one or more mpsk crater.csv files, with the measured maximum.

    docs/plot_crater.py OUT.png LABEL=results/droplet_impact/crater.csv [LABEL=...]

Needs Debian's python3-matplotlib (the setup script installs it); run with /usr/bin/python3.
"""
import csv
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("needs matplotlib: apt-get install python3-matplotlib, then run with /usr/bin/python3")

MEASURED_MM = 4.115  # maximum crater depth measured in the study
STUDY_MM = 4.547     # the study's simulation


def read(path):
    t, depth = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            d = float(row["crater_depth"])
            if d == d:  # NaN: no crater floor under the axis at that time
                t.append(1e3 * float(row["time"]))
                depth.append(1e3 * d)
    return t, depth


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, ax = plt.subplots(figsize=(7, 4))
    for arg in sys.argv[2:]:
        label, _, path = arg.rpartition("=")  # labels may contain "="
        t, d = read(path)
        label = label or path
        ax.plot(t, d, label=label)
    ax.axhline(MEASURED_MM, color="k", ls="--", label="measured maximum 4.115 mm")
    ax.axhline(STUDY_MM, color="grey", ls=":", label="study's simulation 4.547 mm")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("crater depth (mm)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)


if __name__ == "__main__":
    main()
