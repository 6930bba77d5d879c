#!/usr/bin/python3
"""Re-runs docs/models.md's static-drop and oscillating-drop tables through the binary and writes
the data files behind them (issue 29: every quoted figure names its run and agrees with its data):

    docs/data/models_static_drop_openmp.csv        one row per row of the "Static drop" table
    docs/data/models_oscillating_drop_openmp.csv   one row per row of "Oscillating drop, mode 2"

    docs/measure_models.py [--binary B] [--runs DIR] [--only ROW ...] [--measure-only]

The figures are measured as the regression tests measure them (tests/regression/
test_static_drop.cpp and drop_figures.hpp are the reference; this file repeats their arithmetic
on the same HDF5 frames):
  static drop   over the frames with time >= 0.1 s: the mean pressure of the fluid particles
                within R/2 of the fluid's centre of mass, per frame; its mean over the frames
                (inner pressure) and frame-to-frame standard deviation (the ±); the largest
                per-frame RMS fluid speed (RMS speed); the largest distance of a fluid particle
                from the centre (max radius); Laplace pressure sigma (d - 1)/R.
  oscillating   the deformation D = <x^2> - <y^2> (3D: <x^2> - (<y^2> + <z^2>)/2) about the
                centre of mass per frame, taken about its mean over frames after 0.3 s; its zero
                crossings (linear interpolation, frame pairs k, k+1 for k = 1 .. n - 2, as the
                test); period = 2 (last - first crossing)/(crossings - 1); Rayleigh's omega^2 =
                c sigma/(rho R^3) (c = n(n^2 - 1) = 6 in 2D, n(n - 1)(n + 2) = 8 in 3D) less the
                viscous rate gamma (2D 2n(n - 1) nu/R^2, 3D Lamb's (n - 1)(2n + 1) nu/R^2),
                period 2 pi/sqrt(omega^2 - gamma^2); shed = fluid particles of the first frame
                minus those of the last. Also each half-period's period estimate 2 (z[k+1] - z[k])
                (their range) and the first two full periods z[2] - z[0], z[4] - z[2]; the peak
                |D| of the first 0.1 s (its first extremum) and the peak |D - mean| of the
                run's last 0.3 s (whether the mode decays). Two rows after the table's are the
                prose's larger start, u = (5x, -2.5y, -2.5z), at R/l0 = 8 (radius 3.0 and 4.0).
Wall: the "in X s wall" the run's log reports (and the elapsed seconds of the whole command).
The runs go one at a time with OMP_NUM_THREADS=2 into --runs (default /tmp/models_runs). Each row
is stamped with DATE, MACHINE and COMMIT below and the binary's own --version line (the binary of
2026-12-22 reports 9a488a3-dirty; src/ and include/ are the same at 9a488a3 and 477c6d4).
Checked against the reference: on the same binary the regression tests print the same figures as
this file's rows (StaticDrop 2D R/l0 = 10 and 20, balanced and csf, 3D R/l0 = 8; OscillatingDrop
2D and 3D decks).
"""
import argparse
import csv
import math
import os
import re
import shlex
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DATE = "2026-12-22"
MACHINE = "2-core OpenMP build machine, 2 threads"
COMMIT = "477c6d4"  # the binary's solver source (src/, include/) is that of 477c6d4
SIGMA, RHO = 0.0728, 1000.0
THREADS = "2"

CSF = 'effects.surface_tension.force="csf"'
U5 = "geometry.fluid.0.velocity_gradient=[[5.0, 0.0, 0.0], [0.0, -2.5, 0.0], [0.0, 0.0, -2.5]]"
S2, S3 = "inputs/analytic/static_drop_2d.toml", "inputs/analytic/static_drop_3d.toml"
O2, O3 = "inputs/analytic/oscillating_drop_2d.toml", "inputs/analytic/oscillating_drop_3d.toml"

# (row id, the table's case label, force, dim, R [m], deck, --set overrides)
STATIC = [
    ("s2d_r10_balanced", "2D, R/l0 = 10", "balanced", 2, 0.01, S2, ["simulation.l0=0.001"]),
    ("s2d_r20_balanced", "2D, R/l0 = 20", "balanced", 2, 0.01, S2, []),
    ("s3d_r8_balanced", "3D, R/l0 = 8", "balanced", 3, 0.008, S3, []),
    ("s3d_r12_balanced", "3D, R/l0 = 12", "balanced", 3, 0.008, S3, ["simulation.l0=0.000667"]),
    ("s2d_r10_csf", "2D, R/l0 = 10", "csf", 2, 0.01, S2, ["simulation.l0=0.001", CSF]),
    ("s2d_r20_csf", "2D, R/l0 = 20", "csf", 2, 0.01, S2, [CSF]),
    ("s3d_r8_csf", "3D, R/l0 = 8", "csf", 3, 0.008, S3, [CSF]),
    ("s3d_r12_csf", "3D, R/l0 = 12", "csf", 3, 0.006, S3,
     ["simulation.l0=0.0005", "geometry.fluid.0.radius=0.006", CSF]),
]
# (row id, the table's run label, force, dim, R [m], mu [Pa s], deck, --set overrides)
OSCILLATING = [
    ("o2d_deck", "2D deck as shipped", "balanced", 2, 0.01, 0.1, O2, []),
    ("o3d_deck", "3D deck as shipped (R/l0 = 10)", "balanced", 3, 0.008, 0.05, O3, []),
    ("o3d_r8", "3D, R/l0 = 8", "balanced", 3, 0.008, 0.05, O3, ["simulation.l0=0.001"]),
    ("o3d_r12", "3D, R/l0 = 12", "balanced", 3, 0.008, 0.05, O3, ["simulation.l0=0.000667"]),
    ("o3d_r8_radius3", "3D, R/l0 = 8, radius 3.0", "balanced", 3, 0.008, 0.05, O3,
     ["simulation.l0=0.001", "effects.surface_tension.radius=3.0"]),
    ("o2d_csf", "2D, csf (the previous default)", "csf", 2, 0.01, 0.1, O2, [CSF]),
    ("o3d_csf", "3D, csf (R/l0 = 10)", "csf", 3, 0.008, 0.05, O3, [CSF]),
    # Not table rows: the prose after the table, a larger start (u = (5x, -2.5y, -2.5z)).
    ("o3d_r8_u5_radius3", "prose: 3D, R/l0 = 8, u = (5x, -2.5y, -2.5z), radius 3.0", "balanced", 3,
     0.008, 0.05, O3, ["simulation.l0=0.001", "effects.surface_tension.radius=3.0", U5]),
    ("o3d_r8_u5_radius4", "prose: 3D, R/l0 = 8, u = (5x, -2.5y, -2.5z), radius 4.0", "balanced", 3,
     0.008, 0.05, O3, ["simulation.l0=0.001", U5]),
]


def run(binary, runs, rid, deck, overrides, measure_only):
    """Runs the deck into RUNS/RID (unless measure_only); the command, the log's wall seconds,
    the elapsed seconds and the sorted frame paths."""
    out = os.path.join(runs, rid)
    args = [binary, "run", deck, "-o", out, "--set", "output.progress_interval=0"]
    for o in overrides:
        args += ["--set", o]
    log = os.path.join(out, "log.txt")
    elapsed = float("nan")
    if not measure_only:
        subprocess.run(["rm", "-rf", out], check=True)
        os.makedirs(out)
        env = dict(os.environ, OMP_NUM_THREADS=THREADS)
        start = time.monotonic()
        with open(log, "w") as f:
            rc = subprocess.run(args, cwd=ROOT, env=env, stdout=f, stderr=subprocess.STDOUT).returncode
        elapsed = time.monotonic() - start
        if rc != 0:
            sys.exit(f"{rid}: mpsk exited {rc}, see {log}")
        with open(os.path.join(out, "elapsed_s.txt"), "w") as f:
            f.write(f"{elapsed:.3f}\n")
    else:
        with open(os.path.join(out, "elapsed_s.txt")) as f:
            elapsed = float(f.read())
    with open(log) as f:
        wall = float(re.search(r" in ([\d.]+) s wall", f.read()).group(1))
    frames = sorted(os.path.join(out, n) for n in os.listdir(out)
                    if n.startswith("frame_") and n.endswith(".h5"))
    command = ("OMP_NUM_THREADS=2 mpsk run " + deck + " -o " + out +
               " --set output.progress_interval=0" + "".join(" --set " + shlex.quote(o) for o in overrides))
    return command, wall, elapsed, frames


def frame(path):
    with h5py.File(path, "r") as f:
        dim = int(f.attrs["dim"])
        fluid = f["type"][()] == 0
        return (float(f.attrs["time"]), float(f.attrs["l0"]), dim,
                f["position"][()].reshape(-1, dim)[fluid], f["velocity"][()].reshape(-1, dim)[fluid],
                f["pressure"][()][fluid])


def static_figures(frames, dim, R):
    pressures, rms, max_radius, particles, l0 = [], 0.0, 0.0, None, None
    for path in frames:
        t, l0, fdim, x, u, p = frame(path)
        assert fdim == dim
        if particles is None:
            particles = len(p)
        if t < 0.1:  # the lattice relaxes first
            continue
        r2 = ((x - x.mean(axis=0)) ** 2).sum(axis=1)
        pressures.append(p[r2 < 0.25 * R * R].mean())
        rms = max(rms, math.sqrt((u ** 2).sum() / len(p)))
        max_radius = max(max_radius, math.sqrt(r2.max()))
    pressures = np.array(pressures)
    mean = pressures.mean()
    scatter = math.sqrt(max(0.0, (pressures ** 2).mean() - mean * mean))
    laplace = (dim - 1) * SIGMA / R
    return dict(particles=particles, l0_m=l0, R_over_l0=round(R / l0, 3), frames_used=len(pressures),
                inner_pressure_Pa=mean, scatter_Pa=scatter, laplace_Pa=laplace,
                error_percent=100.0 * (mean / laplace - 1.0), rms_speed_max_mm_s=1e3 * rms,
                max_radius_over_R=max_radius / R)


def oscillating_figures(frames, dim, R, mu):
    t, D, counts, l0 = [], [], [], None
    for path in frames:
        tt, l0, fdim, x, _, _ = frame(path)
        assert fdim == dim
        r = x - x.mean(axis=0)
        d = r[:, 0] ** 2 - (r[:, 1] ** 2 if dim == 2 else 0.5 * (r[:, 1] ** 2 + r[:, 2] ** 2))
        t.append(tt)
        D.append(d.sum() / len(d))
        counts.append(len(d))
    late = [d for tt, d in zip(t, D) if tt > 0.3]
    mean = sum(late) / max(len(late), 1)
    zeros = []
    for k in range(1, len(t) - 1):
        a, b = D[k] - mean, D[k + 1] - mean
        if a * b < 0.0:
            zeros.append(t[k] + (t[k + 1] - t[k]) * a / (a - b))
    period = 2.0 * (zeros[-1] - zeros[0]) / (len(zeros) - 1)
    early = max(abs(d) for tt, d in zip(t, D) if tt <= 0.1)  # the first extremum
    late_peak = max(abs(d - mean) for tt, d in zip(t, D) if tt >= t[-1] - 0.3)
    halves = [2.0 * (b - a) for a, b in zip(zeros, zeros[1:])]
    c = 6.0 if dim == 2 else 8.0
    gamma = (4.0 if dim == 2 else 5.0) * mu / RHO / (R * R)
    rayleigh = 2.0 * math.pi / math.sqrt(c * SIGMA / (RHO * R ** 3) - gamma * gamma)
    return dict(l0_m=l0, R_over_l0=round(R / l0, 3), frames=len(t), first_fluid=counts[0],
                last_fluid=counts[-1], shed=counts[0] - counts[-1], crossings=len(zeros),
                period_s=period, rayleigh_damped_s=rayleigh,
                error_percent=100.0 * (period / rayleigh - 1.0),
                half_period_estimates_min_s=min(halves), half_period_estimates_max_s=max(halves),
                first_period_s=zeros[2] - zeros[0] if len(zeros) > 2 else float("nan"),
                second_period_s=zeros[4] - zeros[2] if len(zeros) > 4 else float("nan"),
                deformation_first_peak_mm2=1e6 * early, deformation_last_03s_peak_mm2=1e6 * late_peak,
                zero_crossings_s=" ".join(f"{z:.5f}" for z in zeros))


def fmt(v):
    return f"{v:.10g}" if isinstance(v, float) else str(v)


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(v) for k, v in r.items()})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--binary", default="/tmp/models_mpsk/mpsk")
    ap.add_argument("--runs", default="/tmp/models_runs")
    ap.add_argument("--only", nargs="*", help="row ids to run (the others are re-measured from "
                    "their run directories)")
    ap.add_argument("--measure-only", action="store_true",
                    help="re-measure every row from the run directories, run nothing")
    a = ap.parse_args()
    version = subprocess.run([a.binary, "--version"], capture_output=True, text=True).stdout.strip()
    skip = lambda rid: a.measure_only or (a.only is not None and rid not in a.only)

    def common(rid, command, wall, elapsed):
        return dict(date=DATE, machine=MACHINE, commit=COMMIT, binary_version=version,
                    wall_s=wall, elapsed_s=round(elapsed, 3), command=command)

    static = []
    for rid, case, force, dim, R, deck, overrides in STATIC:
        command, wall, elapsed, frames = run(a.binary, a.runs, rid, deck, overrides, skip(rid))
        f = static_figures(frames, dim, R)
        print(f"{rid}: {f['particles']} particles, {f['inner_pressure_Pa']:.3f} ± "
              f"{f['scatter_Pa']:.3f} Pa (Laplace {f['laplace_Pa']:.3f}, "
              f"{f['error_percent']:+.1f} %), RMS <= {f['rms_speed_max_mm_s']:.2f} mm/s, {wall} s",
              flush=True)
        static.append(dict(row=rid, case=case, force=force, dim=dim, R_m=R, **f,
                           **common(rid, command, wall, elapsed)))
    write(os.path.join(ROOT, "docs/data/models_static_drop_openmp.csv"), static)

    osc = []
    for rid, label, force, dim, R, mu, deck, overrides in OSCILLATING:
        command, wall, elapsed, frames = run(a.binary, a.runs, rid, deck, overrides, skip(rid))
        f = oscillating_figures(frames, dim, R, mu)
        print(f"{rid}: period {f['period_s']:.4f} s over {f['crossings'] - 1} half-periods "
              f"(Rayleigh {f['rayleigh_damped_s']:.4f}, {f['error_percent']:+.1f} %), estimates "
              f"{f['half_period_estimates_min_s']:.3f}-{f['half_period_estimates_max_s']:.3f} s, "
              f"first periods {f['first_period_s']:.3f} {f['second_period_s']:.3f} s, shed "
              f"{f['shed']} of {f['first_fluid']}, {wall} s", flush=True)
        osc.append(dict(row=rid, run=label, force=force, dim=dim, R_m=R, mu_Pa_s=mu, **f,
                        **common(rid, command, wall, elapsed)))
    write(os.path.join(ROOT, "docs/data/models_oscillating_drop_openmp.csv"), osc)


if __name__ == "__main__":
    main()
