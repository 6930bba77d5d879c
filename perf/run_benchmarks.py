#!/usr/bin/env python3
"""Runs mpsk_bench over the fixed benchmark scenes and writes results.json, results.csv and
table.md. One command per backend (perf/README.md):

  perf/run_benchmarks.py --backend openmp --bench build/openmp-release/perf/mpsk_bench
  perf/run_benchmarks.py --backend cuda   --bench .device/bin/mpsk_bench
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHASES = ["neighbours", "explicit", "assembly", "solve", "update"]

# Hydrostatic 3D sizes (l0 in m) per backend: 2.3e4 to 1.3e6 particles on CPU, 1.2e5 to 1.7e7 on a GPU.
HYDROSTATIC_L0 = {
    "openmp": [0.01, 0.005, 0.0025, 0.002],
    "cuda": [0.005, 0.0025, 0.00125, 0.001, 0.0008],
}


def scenes(args):
    # The drop-impact scenes first: the preconditioner comparison matters most when time is short.
    coarse = os.path.join(ROOT, "inputs", "droplet_impact_coarse.toml")
    full = os.path.join(ROOT, "inputs", "droplet_impact.toml")
    for m in args.preconditioners:
        over = [f'pressure.preconditioner="{m}"']
        yield f"droplet_coarse_{m}", coarse, over
        if args.backend == "cuda" or args.full:
            yield f"droplet_full_{m}", full, over
    h3d = os.path.join(ROOT, "inputs", "hydrostatic_3d.toml")
    for l0 in HYDROSTATIC_L0[args.backend]:
        yield f"hydrostatic_3d_l0={l0:g}", h3d, [f"simulation.l0={l0}"]
        for m in args.tank_preconditioners:  # the backend's default above, these beside it
            yield (f"hydrostatic_3d_l0={l0:g}_{m}", h3d,
                   [f"simulation.l0={l0}", f'pressure.preconditioner="{m}"'])
    if args.amg:
        amg = ['pressure.solver="hypre-amg"']
        yield "droplet_coarse_hypre-amg", coarse, amg
        for l0 in HYDROSTATIC_L0[args.backend]:
            yield f"hydrostatic_3d_l0={l0:g}_hypre-amg", h3d, [f"simulation.l0={l0}"] + amg


def run_one(args, label, deck, overrides, threads):
    cmd = [args.bench, deck, "--label", label, "--steps", str(args.steps), "--warmup",
           str(args.warmup), "--copy-mib", str(args.copy_mib)]
    for o in overrides:
        cmd += ["--set", o]
    if threads:
        cmd.append(f"--kokkos-threads={threads}")
    t0 = time.time()
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        sys.stderr.write(f"{label}: mpsk_bench failed ({res.returncode}):\n{res.stderr}\n")
        return None
    rec = json.loads(res.stdout.strip().splitlines()[-1])
    rec["threads"] = threads or rec["concurrency"]
    rec["process_seconds"] = time.time() - t0
    sys.stderr.write(f"{label}: {rec['particles']:.0f} particles, "
                     f"{rec['seconds_per_particle_step'] * 1e9:.1f} ns per particle-step, "
                     f"CG {rec['cg_iterations_mean']:.0f} it\n")
    return rec


def flatten(rec):
    row = {k: v for k, v in rec.items() if k != "phases"}
    for p, v in rec["phases"].items():
        row[f"{p}_seconds_per_step"] = v["seconds_per_step"]
        row[f"{p}_share"] = v["share"]
        row[f"{p}_floor_seconds"] = v["floor_seconds"]
    return row


def table(records):
    head = ("| run | thr | particles | ms/step | ns/particle-step | CG it | non-CG ns/particle-step | "
            "CG ns/particle-iteration | "
            + " | ".join(PHASES) + " | step/floor | SpMV GB/s | copy GB/s | SpMV/floor | memory MiB (est.) |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in records:
        shares = " | ".join(f"{100 * r['phases'][p]['share']:.0f}%" for p in PHASES)
        solve = r["phases"]["solve"]["seconds_per_step"]
        rest = (r["seconds_per_step"] - solve) / r["particles"]
        per_it = solve / max(r["cg_iterations_mean"], 1.0) / r["particles"]
        lines.append(
            f"| {r['label']} | {r['threads']} | {r['particles']:.0f} | "
            f"{1e3 * r['seconds_per_step']:.2f} | {1e9 * r['seconds_per_particle_step']:.1f} | "
            f"{r['cg_iterations_mean']:.0f} | {1e9 * rest:.0f} | {1e9 * per_it:.1f} | {shares} | {r['step_over_floor']:.1f} | "
            f"{r['spmv_bandwidth'] / 1e9:.0f} | {r['copy_bandwidth'] / 1e9:.0f} | "
            f"{r['spmv_over_floor']:.2f} | {r['memory_measured_bytes'] / 2**20:.0f} "
            f"({r['memory_estimated_bytes'] / 2**20:.0f}) |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--backend", choices=["openmp", "cuda"], required=True)
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "openmp-release", "perf",
                                                    "mpsk_bench"))
    ap.add_argument("--out", default=None, help="results folder (default perf/results/BACKEND)")
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--warmup", type=int, default=2)
    ap.add_argument("--copy-mib", type=float, default=None,
                    help="MiB per copy array (default 256 on CPU, 2048 on a GPU: at 256 MiB the "
                    "H200's copy read 1.65 TB/s, a third of its peak)")
    ap.add_argument("--threads", type=int, nargs="*", default=None,
                    help="OpenMP thread counts to run (default: 1 and all)")
    ap.add_argument("--preconditioners", nargs="*", default=["jacobi", "sgs", "polynomial"])
    ap.add_argument("--tank-preconditioners", nargs="*", default=[],
                    help="also every hydrostatic tank with each of these (the tanks otherwise "
                         "run the backend's default preconditioner)")
    ap.add_argument("--full", action="store_true", help="also the full drop-impact scene on CPU")
    ap.add_argument("--amg", action="store_true",
                    help="also every scene with pressure.solver = \"hypre-amg\" (an MPI build's "
                         "mpsk_bench, e.g. build/openmp-mpi/perf/mpsk_bench)")
    ap.add_argument("--only", default=None, help="run only labels containing this text")
    args = ap.parse_args()
    if args.copy_mib is None:
        args.copy_mib = 2048 if args.backend == "cuda" else 256
    out = args.out or os.path.join(ROOT, "perf", "results", args.backend)
    os.makedirs(out, exist_ok=True)
    threads = [None]
    if args.backend == "openmp":
        threads = args.threads if args.threads else [1, os.cpu_count()]
    records = []
    for label, deck, over in scenes(args):
        if args.only and args.only not in label:
            continue
        for t in threads:
            # Thread scaling on the smallest and the coarse drop only: the rest at full width.
            if t != threads[-1] and not (label.startswith("hydrostatic_3d_l0=0.01")
                                         or label == "droplet_coarse_jacobi"):
                continue
            rec = run_one(args, label, deck, over, t)
            if rec:
                records.append(rec)
                with open(os.path.join(out, "results.json"), "w") as f:
                    json.dump(records, f, indent=1)
    rows = [flatten(r) for r in records]
    if rows:
        with open(os.path.join(out, "results.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table(records))
    print(table(records))
    return 0 if len(records) == sum(1 for _ in scenes(args)) or args.only else 1


if __name__ == "__main__":
    sys.exit(main())
