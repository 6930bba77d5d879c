#!/usr/bin/env python3
"""Compares a benchmark run with a stored baseline by ratios, so that a faster or slower machine
does not read as a code change: each phase's time per particle-step is expressed in copy-kernel
equivalents (time x copy bandwidth measured in the same process = bytes a plain copy would have
moved meanwhile), and the run's figure is divided by the baseline's. A ratio above
1 + threshold is a slowdown; the exit status is 1 if any phase of any common run shows one.

  perf/compare_baseline.py perf/baselines/openmp.json perf/results/openmp/results.json
"""
import argparse
import json
import sys

PHASES = ["neighbours", "explicit", "assembly", "solve", "update"]


def normalised(rec, phase):
    # Solve time per CG iteration, so that a change in iterations is reported on its own.
    t = rec["phases"][phase]["seconds_per_step"]
    if phase == "solve":
        t /= max(rec["cg_iterations_mean"], 1.0)
    return t * rec["copy_bandwidth"] / rec["particles"]


def key(rec):
    return (rec["label"], rec.get("threads"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("baseline")
    ap.add_argument("run")
    ap.add_argument("--threshold", type=float, default=0.3)
    args = ap.parse_args()
    base = {key(r): r for r in json.load(open(args.baseline))}
    run = {key(r): r for r in json.load(open(args.run))}
    common = [k for k in run if k in base]
    if not common:
        print("no run in common with the baseline")
        return 2
    slow = 0
    print(f"{'run':34} {'thr':>3} " + " ".join(f"{p:>10}" for p in PHASES) + "   CG it")
    for k in common:
        b, r = base[k], run[k]
        cells = []
        for p in PHASES:
            ratio = normalised(r, p) / max(normalised(b, p), 1e-300)
            flag = ratio > 1 + args.threshold
            slow += flag
            cells.append(f"{ratio:9.2f}{'!' if flag else ' '}")
        it = r["cg_iterations_mean"] / max(b["cg_iterations_mean"], 1.0)
        print(f"{k[0]:34} {k[1]!s:>3} " + " ".join(cells) + f"   {it:5.2f}")
    print(f"ratios run/baseline of copy-normalised time per particle-step (solve: per CG "
          f"iteration); '!' marks a slowdown beyond {args.threshold:.0%}")
    return 1 if slow else 0


if __name__ == "__main__":
    sys.exit(main())
