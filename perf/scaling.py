#!/usr/bin/env python3
"""Strong and weak scaling of the domain decomposition (docs/decomposition.md): runs the mpsk
binary of an MPSK_ENABLE_MPI build on 1..N MPI ranks and prints a table (ranks, threads per rank,
particles, steps, seconds per step, ns per particle-step, PPE iterations, the share of the solve),
also written as CSV. A single-rank run with mpsk's own CG (`--cg jacobi,sgs`) is the baseline the
issue asks AMG-PCG to be compared with; `--solvers hypre-amg,jacobi` runs mpsk's CG on every rank
count too (distributed: owned rows per rank, ghost entries refreshed before each product).

  perf/scaling.py --mpsk build/openmp-mpi/mpsk --ranks 1,2 --threads 1          # strong, CPUs
  perf/scaling.py --mpsk build/openmp-mpi/mpsk --ranks 1,2 --weak               # weak, CPUs
  perf/scaling.py --mpsk .device/mpi/bin/mpsk --ranks 1,2,4,8 --deck inputs/droplet_impact.toml \
      --cg jacobi --cg-threads 1                                   # CUDA build, one GPU a rank

On a machine with several GPUs each rank takes the node-local rank modulo the GPUs (Kokkos);
the `devices` column records where each rank ran, as the run printed it.

Strong: the same deck (--deck, default the 3D hydrostatic tank) on every rank count. Weak: the
2D hydrostatic tank widened with the rank count (the same particles per rank). Run it on a quiet
machine: ranks that share cores with another busy process wait for each other at every exchange.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile

DONE = re.compile(r"mpsk: done: (\d+) steps to t = \S+ s in ([\d.e+-]+) s wall \(([\d.e+-]+) s per "
                  r"particle-step\), CG iterations mean ([\d.]+) max (\d+)")
PHASES = re.compile(r"time per phase: (.*)")


def run(args, ranks, threads, deck, sets, solver):
    out = tempfile.mkdtemp(prefix="mpsk-scaling-")
    cmd = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
           "-np", str(ranks), "-x", f"OMP_NUM_THREADS={threads}"]
    cmd += [args.mpsk, "run", deck, "-o", out, "--set", "output.progress_interval=0",
            "--set", "output.interval=1e9", "--set", "output.checkpoint_interval=0",
            "--set", f"simulation.end_time={args.end_time}"]
    if solver == "hypre-amg":
        cmd += ["--set", 'pressure.solver="hypre-amg"']
    else:
        cmd += ["--set", 'pressure.solver="cg"', "--set", f'pressure.preconditioner="{solver}"']
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    text = p.stdout + p.stderr
    m = DONE.search(text)
    if p.returncode != 0 or not m:
        sys.exit(f"scaling: {' '.join(cmd)} failed ({p.returncode}):\n{text[-2000:]}")
    steps, wall, pps, mean_it = int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))
    phases = PHASES.search(text).group(1) if PHASES.search(text) else ""
    placed = re.search(r"mpsk: \d+ MPI ranks(?: on |, )(.*)", text)
    solve = re.search(r"solve (\d+)%", phases)
    check = subprocess.run([args.mpsk, "check", deck] + [a for s in sets for a in ("--set", s)],
                           capture_output=True, text=True).stdout
    particles = int(re.search(r"particles\s+(\d+)", check).group(1))
    return {"ranks": ranks, "threads": threads, "solver": solver if solver == "hypre-amg" else f"cg+{solver}",
            "particles": particles, "steps": steps, "seconds_per_step": wall / steps,
            "ns_per_particle_step": pps * 1e9, "iterations": mean_it,
            "solve_share": int(solve.group(1)) / 100 if solve else float("nan"),
            "devices": placed.group(1) if placed else "one rank"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mpsk", required=True)
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per rank")
    ap.add_argument("--deck", default="inputs/hydrostatic_3d.toml")
    ap.add_argument("--set", action="append", default=[], help="extra deck overrides")
    ap.add_argument("--end-time", type=float, default=0.003, help="simulated time per run")
    ap.add_argument("--weak", action="store_true", help="widen the 2D tank with the rank count")
    ap.add_argument("--cg", default="", help="single-rank CG baselines, e.g. jacobi,sgs")
    ap.add_argument("--solvers", default="hypre-amg",
                    help="solvers of the runs on every rank count: hypre-amg and CG "
                         "preconditioners (jacobi, polynomial, sgs, none), e.g. hypre-amg,jacobi")
    ap.add_argument("--cg-threads", type=int, default=0,
                    help="OpenMP threads of the CG baselines (default: ranks x threads of the largest run)")
    ap.add_argument("--out", default="perf/results/scaling.csv")
    args = ap.parse_args()
    rows = []
    rank_counts = [int(r) for r in args.ranks.split(",")]
    cg_threads = args.cg_threads or max(rank_counts) * args.threads
    for solver in [s for s in args.cg.split(",") if s]:
        rows.append(run(args, 1, cg_threads, args.deck, args.set, solver))
    for n in rank_counts:
        deck, sets = args.deck, list(args.set)
        if args.weak:
            # A tank n times as wide: the 2D column of hydrostatic_2d, 0.2 m per rank.
            deck = "inputs/hydrostatic_2d.toml"
            width = 0.2 * n
            sets += [f"geometry.fluid.0.max=[{width}, 0.2]", f"geometry.tank.0.max=[{width}, 0.3]"]
        for solver in args.solvers.split(","):
            rows.append(run(args, n, args.threads, deck, sets, solver))
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    base = rows[len([s for s in args.cg.split(",") if s])]  # the first solver on one rank
    print("| ranks | threads | solver | particles | s/step | ns/particle-step | iterations | solve share | " + ("efficiency |" if args.weak else "speed-up |"))
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['ranks']} | {r['threads']} | {r['solver']} | {r['particles']} | {r['seconds_per_step']:.3g} | "
              f"{r['ns_per_particle_step']:.0f} | {r['iterations']:.1f} | {r['solve_share']:.0%} | "
              f"{base['seconds_per_step'] / r['seconds_per_step']:.2f} |")


if __name__ == "__main__":
    main()
