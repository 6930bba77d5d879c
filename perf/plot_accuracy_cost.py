#!/usr/bin/python3
"""Pareto plots of the accuracy-cost study: error against wall time, one panel per case, one
marker per knob, the Pareto front drawn through the runs no other run beats on both.

    perf/plot_accuracy_cost.py perf/results/accuracy/accuracy_cost.csv docs/img/accuracy_cost.png [TABLE.md]

With TABLE.md, also writes the runs as a markdown table (error and cost relative to the case's
reference run).

Needs Debian's python3-matplotlib; run with /usr/bin/python3.
"""
import csv
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("needs matplotlib: apt-get install python3-matplotlib, then run with /usr/bin/python3")

PHYSICS = {"sigma"}

LABELS = {
    "hydrostatic": "hydrostatic 2D: RMS (p - rho g (H-z)) / rho g H",
    "dam_break": "dam break 2D: RMS front error vs Martin & Moyce",
    "poiseuille": "Poiseuille start-up 2D: RMS (u - exact) / u_centre",
    "laplace": "static drop 2D: |P - sigma/R| / (sigma/R)",
    "laplace3d": "static drop 3D: |P - 2 sigma/R| / (2 sigma/R)",
    "oscillation": "oscillating drop 2D: |T - T_Rayleigh| / T",
    "oscillation3d": "oscillating drop 3D: |T - T_Rayleigh| / T",
    "drop": "drop impact: |crater - 4.115 mm| / 4.115 mm",
    "drop_history": "drop impact: RMS (depth(t) - finest) / finest max",
}


def with_history(rows):
    """The drop runs once more as case drop_history, error = their crater history's RMS distance
    from the finest run's (itself left out: zero on a log axis)."""
    extra = []
    for r in rows:
        h = r.get("history_error", "")
        if r["case"] == "drop" and h not in ("", "nan") and float(h) > 0:
            extra.append(dict(r, case="drop_history", error=h))
    return rows + extra


def table(all_rows, path):
    lines = ["| case | knob | value | error | error / reference | run time [s] | time / reference "
             "| time per step [ms] | CG iterations | particles | exit |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    ref = {r["case"]: r for r in all_rows if r["knob"] == "reference" and r["exit_code"] == "0"}
    for r in all_rows:
        # The history error's reference run is the finest (zero); times against the drop's reference.
        history = r["case"] == "drop_history"
        base = ref.get("drop" if history else r["case"])
        ok = r["exit_code"] == "0" and r["error"] not in ("", "nan")
        t = float(r["run_seconds"]) if r["run_seconds"] else None
        e = float(r["error"]) if ok else None
        ratio_e = f"{e / float(base['error']):.2f}" if ok and base and not history else "-"
        ratio_t = f"{t / float(base['run_seconds']):.2f}" if t and base else "-"
        step = f"{1e3 * float(r['seconds_per_step']):.2f}" if r["seconds_per_step"] else "-"
        err = f"{e:.4f}" if ok else "failed"
        run = f"{t:.1f}" if t else "-"
        lines.append(f"| {r['case']} | {r['knob']} | {r['value']} | {err} | {ratio_e} | {run} | "
                     f"{ratio_t} | {step} | {r['cg_iterations_mean'] or '-'} | "
                     f"{r['particles'] or '-'} | {r['exit_code']} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {path}")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    all_rows = with_history(list(csv.DictReader(open(sys.argv[1]))))
    if len(sys.argv) == 4:
        table(all_rows, sys.argv[3])
    rows = [r for r in all_rows if r["exit_code"] == "0" and r["error"] not in ("", "nan")]
    cases = [c for c in LABELS if any(r["case"] == c for r in rows)]
    cols = min(4, len(cases))
    grid = (len(cases) + cols - 1) // cols
    fig, axes = plt.subplots(grid, cols, figsize=(5.2 * cols, 4.2 * grid), squeeze=False)
    for ax in axes.flat[len(cases):]:
        ax.axis("off")
    for ax, case in zip(axes.flat, cases):
        runs = [r for r in rows if r["case"] == case]
        for knob in dict.fromkeys(r["knob"] for r in runs):
            pts = [(float(r["run_seconds"] or r["wall_seconds"]), float(r["error"]), r["value"])
                   for r in runs if r["knob"] == knob]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], label=knob, s=28,
                       marker="*" if knob == "reference" else "o")
            for t, e, v in pts:
                ax.annotate(v, (t, e), fontsize=6, xytext=(3, 2), textcoords="offset points")
        # The sigma reading changes the physics, not the numerics: not an option on the front.
        pts = sorted((float(r["run_seconds"] or r["wall_seconds"]), float(r["error"]))
                     for r in runs if r["knob"] not in PHYSICS)
        front, best = [], math.inf
        for t, e in pts:
            if e < best:
                front.append((t, e))
                best = e
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=0.8, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time of the run [s]")
        ax.set_ylabel("error")
        ax.set_title(LABELS[case], fontsize=9)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=6)
    machine = {r["machine"] + " (" + r["backend"] + ")" for r in rows}
    fig.suptitle("mpsk accuracy against cost, " + ", ".join(sorted(machine)), fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=130)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
