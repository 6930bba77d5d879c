#!/usr/bin/python3
"""Convergence of the maximum crater depth with l0: the H200 runs of 2026-12-20 (main at babf219).

    /usr/bin/python3 docs/crater_convergence.py [> docs/data/crater_convergence_h200_2026-12-20.txt]

Fits d(h) = d_inf + C h^p exactly through the three sigma-as-printed maxima (R/l0 = 5, 6, 8),
solving for p numerically, and gives beside it the two-point Richardson estimates from the two
finest runs for an assumed p = 1 and p = 2, the sensitivity of the fit to the last digit of
the depths, and the same fit on the 1 ms frame maxima read from the runs' crater.csv files.
"""
import csv
import math
import os

MEASURED_MM = 4.115  # MPS_SPEC.md: measured maximum crater depth
STUDY_MM = 4.547     # the study's own MPS at l0 = 0.2 mm

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data", "crater-h200-2026-12-20")

# (file prefix, l0 in mm, per-step maximum in mm from the run summary, docs/data/crater-h200-2026-12-20/README.md)
RUNS = [("r5", 0.2, 4.408), ("r6", 1.0 / 6.0, 4.296), ("r8", 0.125, 4.258)]


def frame_max(prefix):
    """Largest crater_depth of a run's 1 ms frames, in mm, and its time in ms."""
    best = (-math.inf, 0.0)
    with open(os.path.join(DATA, prefix + "_crater.csv")) as f:
        for row in csv.DictReader(f):
            d = float(row["crater_depth"])
            if d == d and 1e3 * d > best[0]:
                best = (1e3 * d, 1e3 * float(row["time"]))
    return best


def ratio(p, h):
    """(h1^p - h2^p) / (h2^p - h3^p); its limit for p -> 0 is ln(h1/h2) / ln(h2/h3)."""
    if p < 1e-9:
        return math.log(h[0] / h[1]) / math.log(h[1] / h[2])
    a, b, c = (x**p for x in h)
    return (a - b) / (b - c)


def fit(h, d):
    """Exact fit of d = d_inf + C h^p through three points; None when no p > 0 fits."""
    if not (d[0] - d[1]) * (d[1] - d[2]) > 0:
        return None  # not monotone: no p > 0
    target = (d[0] - d[1]) / (d[1] - d[2])
    lo, hi = 0.0, 1.0
    if target <= ratio(lo, h):
        return None  # the steps shrink more slowly than any positive order allows
    while ratio(hi, h) < target:
        hi *= 2.0
        if hi > 1e3:
            return None
    for _ in range(200):  # ratio() increases with p for h1 > h2 > h3
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ratio(mid, h) < target else (lo, mid)
    p = 0.5 * (lo + hi)
    c = (d[1] - d[2]) / (h[1] ** p - h[2] ** p)
    return p, d[2] - c * h[2] ** p, c


def richardson(h_coarse, d_coarse, h_fine, d_fine, p):
    r = h_coarse / h_fine
    return d_fine + (d_fine - d_coarse) / (r**p - 1.0)


def err(d):
    return 100.0 * (d - MEASURED_MM) / MEASURED_MM


def report(title, h, d):
    print(title)
    for hi, di in zip(h, d):
        print(f"  l0 = {hi:.4f} mm (R/l0 = {1.0 / hi:.0f}): {di:.3f} mm, {err(di):+.1f} % vs {MEASURED_MM} mm")
    print(f"  change of depth: {d[1] - d[0]:+.3f} mm (R/l0 5 -> 6), {d[2] - d[1]:+.3f} mm (6 -> 8)")
    f = fit(h, d)
    if f is None:
        print("  three-point fit: no p > 0 fits these depths")
    else:
        p, dinf, c = f
        print(f"  three-point fit d = d_inf + C h^p: p = {p:.2f}, d_inf = {dinf:.3f} mm "
              f"({err(dinf):+.1f} %), C = {c:.4g} mm^(1-p)")
    for q in (1, 2):
        r = richardson(h[1], d[1], h[2], d[2], q)
        print(f"  Richardson from the two finest, p = {q}: d_inf = {r:.3f} mm ({err(r):+.1f} %)")
    for q in (1, 2):  # does the pair of coarser runs predict the finest one?
        c = (d[0] - d[1]) / (h[0] ** q - h[1] ** q)
        pred = d[1] - c * (h[1] ** q - h[2] ** q)
        print(f"  p = {q} through R/l0 = 5 and 6 predicts {pred:.3f} mm at R/l0 = 8 (measured {d[2]:.3f})")
    h10 = 0.1  # would a fourth run at R/l0 = 10 tell the models apart?
    preds = []
    for q in (1, 2):
        r = richardson(h[1], d[1], h[2], d[2], q)
        preds.append((f"p = {q}", r + (d[2] - r) * (h10 / h[2]) ** q))
    if f is not None:
        preds.append((f"the fit (p = {f[0]:.2f})", f[1] + f[2] * h10 ** f[0]))
    print("  predicted at R/l0 = 10 (l0 = 0.1 mm): "
          + ", ".join(f"{name} {v:.3f} mm" for name, v in preds))
    return f


def main():
    h = [r[1] for r in RUNS]
    d = [r[2] for r in RUNS]
    print("Maximum crater depth, inputs/droplet_impact.toml, sigma = 0.002361 N/m, one NVIDIA H200,")
    print("main at babf219, 2026-12-20, CG + Jacobi; measured 4.115 mm, the study's MPS 4.547 mm.")
    print()
    report("Per-step maxima (run summaries, data/crater-h200-2026-12-20/README.md):", h, d)
    print()
    print("  sensitivity of the fit: one depth moved by 0.005 mm / 0.010 mm")
    for i, (name, _, _) in enumerate(RUNS):
        for delta in (-0.010, -0.005, 0.005, 0.010):
            dd = list(d)
            dd[i] += delta
            f = fit(h, dd)
            txt = "no p > 0 fits" if f is None else f"p = {f[0]:.2f}, d_inf = {f[1]:.3f} mm ({err(f[1]):+.1f} %)"
            print(f"    {name} {delta:+.3f} mm: {txt}")
    print()
    frames = [frame_max(r[0]) for r in RUNS]
    for (name, _, _), (fd, ft) in zip(RUNS, frames):
        print(f"  {name}_crater.csv: frame maximum {fd:.3f} mm at {ft:.0f} ms")
    print()
    report("1 ms frame maxima (*_crater.csv):", h, [x[0] for x in frames])


if __name__ == "__main__":
    main()
