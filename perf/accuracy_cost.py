#!/usr/bin/env python3
"""The accuracy-cost study (docs/accuracy-cost.md): for each knob that trades time for accuracy,
run the cases below through the mpsk binary, measure the error against an analytic result or a
measurement and the cost (wall time, time per step, CG iterations, particles), write one CSV row
per run.

  perf/accuracy_cost.py --mpsk build/openmp-release/mpsk --sizes reduced --out perf/results/accuracy
  perf/accuracy_cost.py --mpsk .device/bin/mpsk --sizes full --out $OUT/accuracy     # on the GPU

Cases and error measures:
  hydrostatic  inputs/hydrostatic_2d.toml to 1 s: RMS of (p - rho g (H - z)) / (rho g H) over fluid
               particles, mean over the frames of 0.5-1 s.
  dam_break    inputs/dam_break_2d.toml: RMS relative error of the surge front x/a against Martin &
               Moyce (1952) at the measured times before the front reaches the far wall.
  poiseuille   inputs/analytic/poiseuille_2d.toml: start-up of plane Poiseuille flow, largest over
               the frames of RMS(u - u_exact) / u_exact(centre, t) against the exact series.
  laplace      inputs/analytic/static_drop_2d.toml (laplace3d: static_drop_3d.toml):
               |P - (d-1) sigma/R| / ((d-1) sigma/R), P the mean pressure inside R/2 over the frames
               after 0.1 s (curvature surface-tension model).
  oscillation  inputs/analytic/oscillating_drop_2d.toml (oscillation3d: _3d.toml): |T -
               T_Rayleigh,damped| / T of mode 2, T from the zero crossings of <x^2> - <y^2>
               (3D: <x^2> - (<y^2> + <z^2>)/2).
  drop         inputs/droplet_impact_coarse.toml (reduced) or droplet_impact.toml (full) to 20 ms:
               maximum crater depth against the measured 4.115 mm (relative error; the signed
               depth in crater_mm); history_error: RMS over the 1 ms frames of the crater depth
               minus the finest run's (smallest l0, the reference among equals), relative to the
               finest run's maximum depth.
Frames are read with h5py (Debian: python3-h5py; run with /usr/bin/python3).
"""
import argparse
import csv
import glob
import math
import os
import re
import subprocess
import sys
import time

try:
    import h5py
    import numpy as np
except ImportError:
    sys.exit("accuracy_cost.py needs h5py and numpy (apt-get install python3-h5py; /usr/bin/python3)")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MEASURED_CRATER_MM = 4.115
HYPRE = False  # set from `mpsk --version`: MPI builds offer pressure.solver = "hypre-amg"
# Martin & Moyce 1952, square column (T = t sqrt(2g/a), Z = x_front/a); as in tests/regression.
MARTIN_MOYCE = [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134)]


def knobs(case, sizes):
    """(knob, value label, --set overrides) for each run of a case; the first is the reference."""
    if case == "hydrostatic":
        yield "reference", "defaults", []
        for l0 in ([0.02, 0.005] if sizes == "reduced" else [0.02, 0.005, 0.0025]):
            yield "l0", f"{l0:g}", [f"simulation.l0={l0}"]
        for dt in [2e-3, 5e-4]:
            yield "dt", f"{dt:g}", [f"simulation.dt={dt}"]
        for s in ["kondo2011", "mixed", "ecs"]:
            yield "source", s, [f'pressure.source="{s}"']
        yield from PPE_OPTIONS
        yield "gradient", "iribe", ['operators.gradient="iribe"']
        for r in [2.1, 4.0]:
            yield "radius_laplacian", f"{r:g}", [f"operators.radius_laplacian={r}"]
        for r in [2.4, 3.1]:
            yield "radius_number_density", f"{r:g}", [f"operators.radius_number_density={r}"]
            yield "radius_gradient", f"{r:g}", [f"operators.radius_gradient={r}"]
        for tol in [1e-4, 1e-6, 1e-10]:
            yield "tolerance", f"{tol:g}", [f"pressure.tolerance={tol}"]
        for m in ["jacobi", "polynomial", "sgs", "amg"]:
            yield "preconditioner", m, [f'pressure.preconditioner="{m}"']
        if HYPRE:
            yield "solver", "hypre-amg", ['pressure.solver="hypre-amg"']
        # The quiet long-run settings of tests/decks/stability/hydrostatic_long_2d.toml.
        for l0, dt in ([(0.02, 1e-3), (0.01, 1e-3), (0.01, 5e-4), (0.005, 1e-3)] if sizes == "reduced"
                       else [(0.02, 1e-3), (0.01, 1e-3), (0.01, 5e-4), (0.005, 1e-3), (0.0025, 1e-3)]):
            yield "quiet", f"l0={l0:g},dt={dt:g}", QUIET + [f"simulation.l0={l0}", f"simulation.dt={dt}"]
    elif case == "dam_break":
        yield "reference", "defaults", []
        for l0 in ([0.01, 0.0025] if sizes == "reduced" else [0.01, 0.0025, 0.00125]):
            yield "l0", f"{l0:g}", [f"simulation.l0={l0}"]
        for c in [0.1, 0.4]:
            yield "courant", f"{c:g}", [f"simulation.courant={c}"]
        for s in ["kondo2011", "mixed", "ecs"]:
            yield "source", s, [f'pressure.source="{s}"']
        yield from PPE_OPTIONS
        yield "gradient", "iribe", ['operators.gradient="iribe"']
        for r in [3.1]:
            yield "radius_laplacian", f"{r:g}", [f"operators.radius_laplacian={r}"]
        for r in [2.4, 3.1]:
            yield "radius_number_density", f"{r:g}", [f"operators.radius_number_density={r}"]
            yield "radius_gradient", f"{r:g}", [f"operators.radius_gradient={r}"]
        for tol in [1e-4, 1e-6]:
            yield "tolerance", f"{tol:g}", [f"pressure.tolerance={tol}"]
        for m in ["jacobi", "amg"]:
            yield "preconditioner", m, [f'pressure.preconditioner="{m}"']
        if HYPRE:
            yield "solver", "hypre-amg", ['pressure.solver="hypre-amg"']
        yield "wall", "mirror", ['effects.viscosity={wall="mirror"}']
        yield "quiet", "l0=0.005", QUIET
    elif case == "poiseuille":
        # dt at the viscous diffusion limit 0.2 l0^2 / nu of each resolution.
        yield "reference", "defaults", []
        for l0 in ([0.0005] if sizes == "reduced" else [0.0005, 0.00025]):
            yield "l0", f"{l0:g}", [f"simulation.l0={l0}", f"simulation.dt={0.2 * l0 * l0 / 1e-3:g}"]
        for l0 in [0.001, 0.0005]:
            yield "wall", f"fixed,l0={l0:g}", ["effects.viscosity=true", f"simulation.l0={l0}",
                                               f"simulation.dt={0.2 * l0 * l0 / 1e-3:g}"]
        yield "dt", "1e-4", ["simulation.dt=1e-4"]
        for r in [2.1, 3.1]:
            yield "radius_laplacian", f"{r:g}", [f"operators.radius_laplacian={r}"]
        yield "laplacian", "higher_order", ['pressure.laplacian="higher_order"']
    elif case == "laplace":
        yield "reference", "defaults", []
        yield "l0", "0.001", ["simulation.l0=0.001"]
        yield "surface_tension_radius", "3.1", ["effects.surface_tension.radius=3.1"]
        yield "dt", "2.5e-4", ["simulation.dt=2.5e-4"]
        yield "force", "csf", ['effects.surface_tension.force="csf"']
        yield "model", "kondo2007", ['effects.surface_tension.model="kondo2007"',
                                     "effects.surface_tension.radius=3.1"]
    elif case == "laplace3d":
        yield "reference", "defaults", []
        yield "l0", "0.000667", ["simulation.l0=0.000667"]
        yield "force", "csf", ['effects.surface_tension.force="csf"']
    elif case == "oscillation":
        yield "reference", "defaults", []
        yield "l0", "0.001", ["simulation.l0=0.001"]
        yield "surface_tension_radius", "3.1", ["effects.surface_tension.radius=3.1"]
        yield "force", "csf", ['effects.surface_tension.force="csf"']
        yield "model", "kondo2007", ['effects.surface_tension.model="kondo2007"',
                                     "effects.surface_tension.radius=3.1"]
    elif case == "oscillation3d":
        yield "reference", "defaults", []
        yield "l0", "0.001", ["simulation.l0=0.001", "simulation.dt=1e-3"]
        yield "force", "csf", ['effects.surface_tension.force="csf"']
    elif case == "drop":
        yield "reference", "defaults", []
        yield "surface_tension_radius", "2.1", ["effects.surface_tension.radius=2.1"]
        yield "sigma", "0.02361", ["effects.surface_tension.sigma=0.02361"]
        yield "gradient", "standard", ['operators.gradient="standard"']
        yield "source", "standard", ['pressure.source="standard"']
        yield "source", "ecs", ['pressure.source="ecs"']
        yield from PPE_OPTIONS
        # The drop's mass (issue 25): whole shells nearest the sphere's volume (geometry.fluid.1).
        yield "fill", "volume", ['geometry.fluid.1.fill="volume"']
        for m in ["jacobi", "amg"]:
            yield "preconditioner", m, [f'pressure.preconditioner="{m}"']
        if sizes == "full":
            # Whole multiples of the 25 mm tank and the 7 mm pool (0.4 and 0.3 mm are not).
            for l0 in ["0.0005", "0.00033333333333333", "0.00025"]:
                yield "l0", l0[:8], [f"simulation.l0={l0}"]


# The PPE's options that depart from the spec (docs/models.md, docs/validation-core.md "A quiet
# start"): the higher-order Laplacian and a surface particle's Dirichlet head.
PPE_OPTIONS = [("laplacian", "higher_order", ['pressure.laplacian="higher_order"']),
               ("surface_depth", "0.5", ["pressure.surface_depth=0.5"])]

QUIET = ['pressure.source="mixed"', 'operators.gradient="iribe"', "operators.surface_beta=0.95",
         "effects.collision={distance=0.9,restitution=0.2}"]

DECKS = {
    "hydrostatic": ("inputs/hydrostatic_2d.toml", ["output.interval=0.05"]),
    "dam_break": ("inputs/dam_break_2d.toml", ["output.interval=0.01"]),
    "poiseuille": ("inputs/analytic/poiseuille_2d.toml", []),
    "laplace": ("inputs/analytic/static_drop_2d.toml", []),
    "oscillation": ("inputs/analytic/oscillating_drop_2d.toml", []),
    "laplace3d": ("inputs/analytic/static_drop_3d.toml", []),
    "oscillation3d": ("inputs/analytic/oscillating_drop_3d.toml", []),
    "drop": (None, ["simulation.end_time=0.02", "output.interval=0.001"]),
}


def frames(directory):
    for path in sorted(glob.glob(os.path.join(directory, "frame_*.h5"))):
        with h5py.File(path, "r") as f:
            yield {k: np.array(f[k]) for k in ("position", "velocity", "pressure", "type")} | {
                "time": float(f.attrs["time"]), "l0": float(f.attrs["l0"])}


def hydrostatic_error(directory):
    errors = []
    H = None
    for f in frames(directory):
        fluid = f["type"] == 0
        y = f["position"][fluid][:, -1]
        if H is None:
            H = y.max() + 0.5 * f["l0"]  # the initial column height
        if f["time"] < 0.5 - 1e-9:
            continue
        rho_g = 1000.0 * 9.81
        e = (f["pressure"][fluid] - rho_g * (H - y)) / (rho_g * H)
        errors.append(math.sqrt(float(np.mean(e * e))))
    return sum(errors) / len(errors) if errors else float("nan")


def dam_break_error(directory):
    a, g, width = 0.1, 9.81, 0.4
    front = []
    for f in frames(directory):
        fluid = f["type"] == 0
        x = f["position"][fluid][:, 0].max() + 0.5 * f["l0"]
        front.append((f["time"] * math.sqrt(2 * g / a), x / a))
    errs = []
    for T, Z in MARTIN_MOYCE:
        if Z > width / a - 0.2 or not front or front[-1][0] < T:
            continue
        for (T0, Z0), (T1, Z1) in zip(front, front[1:]):
            if T1 >= T:
                z = Z0 + (T - T0) / (T1 - T0) * (Z1 - Z0)
                errs.append((z - Z) / Z)
                break
    return math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else float("nan")


def poiseuille_exact(y, t, g=0.8, nu=1e-3, H=0.01):
    u = g / (2 * nu) * y * (H - y)
    for n in range(1, 400, 2):
        u = u - 4 * g * H * H / (nu * math.pi ** 3 * n ** 3) * np.sin(n * math.pi * y / H) * \
            math.exp(-n * n * math.pi ** 2 * nu * t / (H * H))
    return u


def poiseuille_error(directory):
    worst = float("nan")
    for f in frames(directory):
        if f["time"] <= 0.0:
            continue
        fluid = f["type"] == 0
        y = f["position"][fluid][:, 1]
        e = f["velocity"][fluid][:, 0] - poiseuille_exact(y, f["time"])
        err = math.sqrt(float(np.mean(e * e))) / float(poiseuille_exact(0.005, f["time"]))
        worst = err if math.isnan(worst) else max(worst, err)
    return worst


SIGMA = 0.0728  # every drop deck
# case: (dim, drop radius, viscosity) of its deck
DROPS = {"laplace": (2, 0.01, 0.05), "laplace3d": (3, 0.008, 0.05), "oscillation": (2, 0.01, 0.1),
         "oscillation3d": (3, 0.008, 0.05)}


def centred(f):
    fluid = f["type"] == 0
    x = f["position"][fluid]
    return fluid, x - x.mean(axis=0)


def laplace_error(directory, dim, radius):
    p = []
    for f in frames(directory):
        if f["time"] >= 0.1:
            fluid, x = centred(f)
            p.append(float(np.mean(f["pressure"][fluid][np.linalg.norm(x, axis=1) < 0.5 * radius])))
    return abs(np.mean(p) / ((dim - 1) * SIGMA / radius) - 1.0) if p else float("nan")


def oscillation_error(directory, dim, radius, viscosity, density=1000.0):
    t, d = [], []
    for f in frames(directory):
        _, x = centred(f)
        t.append(f["time"])
        side = x[:, 1] ** 2 if dim == 2 else 0.5 * (x[:, 1] ** 2 + x[:, 2] ** 2)
        d.append(float(np.mean(x[:, 0] ** 2 - side)))
    t, d = np.array(t), np.array(d)
    d = d - d[t > 0.3].mean()
    zeros = [t[k] + (t[k + 1] - t[k]) * d[k] / (d[k] - d[k + 1])
             for k in range(1, len(d) - 1) if d[k] * d[k + 1] < 0]
    if len(zeros) < 3:
        return float("nan")
    period = 2 * (zeros[-1] - zeros[0]) / (len(zeros) - 1)
    # Mode 2: Rayleigh's omega^2 (2D n(n^2-1), 3D n(n-1)(n+2)) less the viscous damping rate.
    omega2 = (6 if dim == 2 else 8) * SIGMA / (density * radius ** 3)
    gamma = (4 if dim == 2 else 5) * viscosity / density / radius ** 2
    return abs(period * math.sqrt(omega2 - gamma ** 2) / (2 * math.pi) - 1.0)


def drop_error(log):
    """|error| of the run's maximum crater depth, the depth in mm, and the summary line for the note."""
    m = re.search(r"crater: maximum depth (([0-9.eE+-]+) mm at t = [0-9.eE+-]+ s)", log)
    if not m:
        return float("nan"), float("nan"), ""
    depth = float(m.group(2))
    return abs(depth - MEASURED_CRATER_MM) / MEASURED_CRATER_MM, depth, "maximum depth " + m.group(1)


def crater_history(directory):
    """{time rounded to 0.1 ms: depth in m} from a run's crater.csv (empty if there is none)."""
    path = os.path.join(directory, "crater.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {round(float(r["time"]), 4): float(r["crater_depth"]) for r in csv.DictReader(f)
                if r["crater_depth"] not in ("", "nan")}


def history_errors(rows):
    """Sets history_error on every drop row: RMS(depth - finest depth) / finest maximum depth over
    the frame times both runs have; the finest run is the one with the smallest l0."""
    drops = [r for r in rows if r["case"] == "drop" and r["exit_code"] == 0]
    if not drops:
        return
    def l0_of(r):
        m = re.search(r"simulation\.l0=([0-9.eE+-]+)", r["overrides"])
        return float(m.group(1)) if m else 0.0  # the shipped deck's l0 is the finest swept
    ref = min(drops, key=l0_of)["history"]
    scale = max(ref.values(), default=0.0)
    for r in drops:
        h = r["history"]
        common = sorted(set(h) & set(ref))
        if common and scale > 0:
            r["history_error"] = math.sqrt(sum((h[t] - ref[t]) ** 2 for t in common) / len(common)) / scale


def run(args, case, knob, value, overrides):
    deck, fixed = DECKS[case]
    if case == "drop":
        deck = "inputs/droplet_impact.toml" if args.sizes == "full" else "inputs/droplet_impact_coarse.toml"
    label = f"{case}_{knob}_{value}".replace("/", "_")
    out = os.path.join(args.out, "runs", label)
    cmd = [args.mpsk, "run", os.path.join(ROOT, deck), "-o", out, "--set", "output.progress_interval=0"]
    for o in fixed + overrides:
        cmd += ["--set", o]
    start = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - start
    log = p.stdout + p.stderr
    row = {"case": case, "knob": knob, "value": value, "overrides": " ".join(overrides),
           "exit_code": p.returncode, "wall_seconds": round(wall, 3)}
    m = re.search(r"done: (\d+) steps to t = ([0-9.eE+-]+) s in ([0-9.eE+-]+) s wall \(([0-9.eE+-]+) s "
                  r"per particle-step\), CG iterations mean ([0-9.]+) max (\d+)", log)
    if m:
        steps = int(m.group(1))
        row.update(steps=steps, run_seconds=float(m.group(3)),
                   seconds_per_step=float(m.group(3)) / max(steps, 1),
                   seconds_per_particle_step=float(m.group(4)), cg_iterations_mean=float(m.group(5)),
                   cg_iterations_max=int(m.group(6)))
    first = os.path.join(out, "frame_000000.h5")
    if os.path.exists(first):
        with h5py.File(first) as f:
            row["particles"] = int(f["type"].shape[0])
    elif m:  # no frame: estimated from the printed time per particle-step (3 digits)
        row["particles"] = round(row["run_seconds"] / row["seconds_per_particle_step"] / max(row["steps"], 1))
    if p.returncode != 0:
        row["error"] = float("nan")
        row["note"] = log.strip().splitlines()[-1][:200] if log.strip() else ""
    elif case == "hydrostatic":
        row["error"] = hydrostatic_error(out)
    elif case == "dam_break":
        row["error"] = dam_break_error(out)
    elif case == "poiseuille":
        row["error"] = poiseuille_error(out)
    elif case.startswith("laplace"):
        row["error"] = laplace_error(out, *DROPS[case][:2])
    elif case.startswith("oscillation"):
        row["error"] = oscillation_error(out, *DROPS[case])
    else:
        row["error"], row["crater_mm"], row["note"] = drop_error(log)  # the error column is |error|
        row["history"] = crater_history(out)  # read once; history_errors compares the runs
    if not args.keep:
        for f in glob.glob(os.path.join(out, "*.h5")):
            os.remove(f)
    return row


FIELDS = ["case", "knob", "value", "overrides", "exit_code", "error", "wall_seconds", "run_seconds",
          "steps", "seconds_per_step", "seconds_per_particle_step", "cg_iterations_mean",
          "cg_iterations_max", "particles", "crater_mm", "history_error", "machine", "backend", "note"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mpsk", required=True, help="the mpsk binary")
    ap.add_argument("--sizes", choices=["reduced", "full"], default="reduced")
    ap.add_argument("--cases", default="hydrostatic,dam_break,poiseuille,laplace,laplace3d,oscillation,"
                    "oscillation3d,drop")
    ap.add_argument("--out", default=os.path.join(ROOT, "perf", "results", "accuracy"))
    ap.add_argument("--machine", default=os.uname().nodename)
    ap.add_argument("--keep", action="store_true", help="keep the frames of every run")
    ap.add_argument("--knobs", help="only these knobs (comma-separated, e.g. reference,solver)")
    args = ap.parse_args()
    wanted = set(args.knobs.split(",")) if args.knobs else None
    os.makedirs(args.out, exist_ok=True)
    version = subprocess.run([args.mpsk, "--version"], capture_output=True, text=True).stdout
    backend = re.search(r"backend (\w+)", version)
    global HYPRE
    HYPRE = "HYPRE" in version
    path = os.path.join(args.out, "accuracy_cost.csv")
    rows = []

    def write():  # rewritten after every run, so an interrupted sweep keeps what it measured
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)

    for case in args.cases.split(","):
        for knob, value, overrides in knobs(case, args.sizes):
            if wanted and knob not in wanted:
                continue
            row = run(args, case, knob, value, overrides)
            row.update(machine=args.machine, backend=backend.group(1) if backend else "?")
            rows.append(row)
            history_errors(rows)
            write()
            print(f"{case:12s} {knob:22s} {value:10s} error {row['error']:.4g} "
                  f"wall {row['wall_seconds']:.1f} s, CG {row.get('cg_iterations_mean', '-')}",
                  flush=True)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
