#!/usr/bin/python3
"""The guard against drift (issue 29): re-derives numbers the docs quote from the data files
behind them and fails when a quoted figure and its data disagree beyond the quoted rounding, or
when a quoted passage is gone (the text changed: update the claim here with it).

    docs/check_figures.py [REPO]        exit 0: every claim holds; 1: the failures are listed

Each claim names a document, a pattern that finds the quoted number (one group), and how the
number follows from a data file. A figure quoted to k decimals must equal the derived value
rounded to k decimals; a signed one (+, −) must have the derived value's sign; thousands
separators ("1,245") are read as the plain number. Add a claim with every data-backed figure a document gains.
"""
import csv
import gzip
import json
import math
import os
import re
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")


def table(rel):
    path = os.path.join(ROOT, rel)
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


def col(rel, name):
    return [float(r[name]) for r in table(rel)]


def max_mm(rel):
    """The largest crater depth of a crater.csv, in mm."""
    return 1e3 * max(v for v in col(rel, "crater_depth") if math.isfinite(v))


def log_crater_mm(rel):
    """The per-step maximum a run's log reports ("crater: maximum depth X mm")."""
    with open(os.path.join(ROOT, rel)) as f:
        return float(re.search(r"crater: maximum depth ([\d.]+) mm", f.read()).group(1))


def log_wall_s(rel):
    """The wall seconds a run's log reports ("in X s wall")."""
    with open(os.path.join(ROOT, rel)) as f:
        return float(re.search(r" in ([\d.]+) s wall", f.read()).group(1))


def cg_mean(rel):
    c = col(rel, "cg_iterations")
    return sum(c) / len(c)


def row(rel, **match):
    for r in table(rel):
        if all(r[k] == v for k, v in match.items()):
            return r
    raise KeyError(f"{rel}: no row {match}")


# The Lobovsky benchmark (docs/validation.md): t* = t sqrt(g/H), p* = p / (rho g H).
LOB_H, LOB_G, LOB_RHO = 0.3, 9.81, 997.0


def lob_run(rel, sensor):
    t = [v * math.sqrt(LOB_G / LOB_H) for v in col(rel, "time")]
    p = [v / (LOB_RHO * LOB_G * LOB_H) for v in col(rel, f"P{sensor}")]
    return t, p


def lob_measured(sensor, curve):
    rel = f"docs/data/lobovsky2014_sensor{sensor}_h300.csv"
    return col(rel, "t_star"), col(rel, f"p_star_{curve}")


def impact(series):
    t, p = series
    return next(tt for tt, v in zip(t, p) if v > 0.5)


def load(series):
    t, p = series
    w = [v for tt, v in zip(t, p) if 3.0 <= tt <= 7.0]
    return sum(w) / len(w)


def peak(series):
    return max(series[1])


LOB5 = "docs/data/lobovsky_2d_h300_l0_5mm_openmp.csv"
LOB10 = "docs/data/lobovsky_2d_h300_l0_10mm_openmp.csv"
H200 = "docs/data/crater-h200-2026-12-20"
VOL = "docs/data/crater-fill-volume-h100-2026-12-22"

# (document, pattern with the number as its one group, the derived value)
CLAIMS = [
    # The crater runs (docs/validation.md's tables, README's headline).
    ("docs/validation.md", r"\*\*4\.408 mm\*\* per step \((4\.\d+) in 1 ms frames\)",
     lambda: max_mm(f"{H200}/r5_crater.csv")),
    ("docs/validation.md", r"\*\*4\.296 mm\*\* per step \((4\.\d+) in 1 ms frames\)",
     lambda: max_mm(f"{H200}/r6_crater.csv")),
    ("docs/validation.md", r"\*\*4\.258 mm\*\* per step \((4\.\d+) in 1 ms frames\)",
     lambda: max_mm(f"{H200}/r8_crater.csv")),
    ("docs/validation.md", r"3\.583 mm per step \((3\.\d+) in 0\.5 ms frames",
     lambda: max_mm("docs/data/crater_coarse_openmp_to20ms.csv")),
    ("docs/validation.md", r"3\.446 mm per step at 18\.75 ms \((3\.\d+)\s+in its 0\.5 ms frames",
     lambda: max_mm("docs/data/crater_coarse_volume_fill_openmp_to20ms.csv")),
    ("docs/validation.md", r"(\d+) fluid particles of the\s+crown's splash",
     lambda: sum(col("docs/data/timeseries_full_h200_to40ms.csv", "removed_particles"))),
    # The volume-filled drop on one H100 (docs/validation.md): per-step maxima and CG means.
    *[("docs/validation.md", rf"\| {run} \|[^\n]*\*\*(\d\.\d+) mm\*\*",
       lambda run=run: log_crater_mm(f"{VOL}/{run}_log.txt"))
      for run in ("r4p", "r4v", "r5v", "r6v", "r8v")],
    *[("docs/validation.md", rf"\| {run} \|[^\n]*\| (\d+\.\d) / \d+ \|",
       lambda run=run: cg_mean(f"{VOL}/{run}_timeseries.csv.gz"))
      for run in ("r4p", "r4v", "r5v", "r6v", "r8v")],
    ("docs/validation.md", r"\| `curvature` \| one H100, 03c6528 \| [\d.]+ s \| (\d+\.\d) / \d+ \|",
     lambda: cg_mean("docs/data/crater-curvature-h100-2026-12-22/r5_curvature_timeseries.csv.gz")),
    ("docs/validation.md", r"\| `curvature` \| one H100, 03c6528 \| ([\d.]+) s \|",
     lambda: log_wall_s("docs/data/crater-curvature-h100-2026-12-22/r5_curvature_log.txt")),
    ("docs/validation.md", r"\| `curvature` \| one H100, 03c6528 \|[^\n]*\*\*(\d\.\d+) mm\*\*",
     lambda: log_crater_mm("docs/data/crater-curvature-h100-2026-12-22/r5_curvature_log.txt")),
    # The CPU solver comparison (README).
    ("README.md", r"2\.17 against (1\.\d+) s at 1\.2e5 particles",
     lambda: float(row("docs/data/scaling_strong_openmp_2cores.csv",
                       solver="cg+jacobi")["seconds_per_step"])),
    ("README.md", r"3\.96 against (2\.\d+) s at 2\.0e5",
     lambda: float(row("docs/data/scaling_strong_2e5_openmp_2cores.csv",
                       solver="cg+jacobi")["seconds_per_step"])),
    # The Lobovsky benchmark's table (docs/validation.md) and README's summary of it.
    ("README.md", r"P1 at\s+t√\(g/H\) = (2\.\d+)", lambda: impact(lob_run(LOB5, 1))),
    ("README.md", r"\(P1\s+(0\.\d+) ρgH against", lambda: load(lob_run(LOB5, 1))),
    ("README.md", r"spikes to (\d\.\d) ρgH", lambda: peak(lob_run(LOB5, 1))),
]
# docs/accuracy-cost.md: the H200 resolution rows' CG means, and the H100 volume-fill rows'
# wall time, CG mean and depth ("| 4 | volume | 508,757 | 24 ms (384 steps) | 22.8 s | ...").
for r_l0, run in ((5, "r5"), (6, "r6"), (8, "r8")):
    CLAIMS.append(("docs/accuracy-cost.md",
                   rf"\| {r_l0} \| [\d./]+ mm \| [\d,]+ \| \d+ ms \(\d+ steps\) \| \d+ s \|[^|]*\|[^|]*\| "
                   r"(\d+\.\d) \|",
                   lambda run=run: cg_mean(f"{H200}/{run}_timeseries.csv.gz")))
for r_l0, fill, run in ((4, "points inside R", "r4p"), (4, "volume", "r4v"), (5, "volume", "r5v"),
                        (6, "volume \\(= points\\)", "r6v"), (8, "volume", "r8v")):
    head = rf"\| {r_l0} \| {fill} \| [\d,]+ \| \d+ ms \(\d+ steps\) \| "
    for g, derive in (
            (1, lambda run=run: log_wall_s(f"{VOL}/{run}_log.txt")),
            (2, lambda run=run: cg_mean(f"{VOL}/{run}_timeseries.csv.gz")),
            (3, lambda run=run: log_crater_mm(f"{VOL}/{run}_log.txt"))):
        CLAIMS.append(("docs/accuracy-cost.md",
                       (head + r"([\d.]+) s \|[^|]*\|[^|]*\| ([\d.]+) \| ([\d.]+) mm \|", g), derive))
# The table's rows: "| P1, 3 mm | impact, ... | lo – hi (median) | l0 = 10 mm | l0 = 5 mm |",
# then "| | mean load, ... | lo – hi (median) | ... |"; bold marks a value inside the band.
NUM = r"\**(\d\.\d+)\**"
for s, name in ((1, "P1, 3 mm"), (2, "P2, 15 mm"), (3, "P3, 30 mm"), (4, "P4, 80 mm")):
    values = r"(\d\.\d+) – (\d\.\d+) \((\d\.\d+)\) \| " + NUM + r" \| " + NUM + r" \|"
    impact_row = re.escape(f"| {name} | impact") + r"[^|]*\| " + values
    load_row = re.escape(f"| {name} | impact") + r"[^\n]*\n\| \| mean load[^|]*\| " + values
    impact_values = (impact(lob_measured(s, "p97.5")), impact(lob_measured(s, "p2.5")),
                     impact(lob_measured(s, "median")), impact(lob_run(LOB10, s)),
                     impact(lob_run(LOB5, s)))
    load_values = (load(lob_measured(s, "p2.5")), load(lob_measured(s, "p97.5")),
                   load(lob_measured(s, "median")), load(lob_run(LOB10, s)),
                   load(lob_run(LOB5, s)))
    for g in range(5):
        CLAIMS.append(("docs/validation.md", (impact_row, g + 1), lambda v=impact_values[g]: v))
        CLAIMS.append(("docs/validation.md", (load_row, g + 1), lambda v=load_values[g]: v))
CLAIMS.append(("docs/validation.md", r"\| P1 \| peak p/\(ρgH\) \|[^|]*\| (\d\.\d+) \|",
               lambda: peak(lob_run(LOB10, 1))))
CLAIMS.append(("docs/validation.md", r"\| P1 \| peak p/\(ρgH\) \|[^|]*\| \d\.\d+ \| (\d\.\d+) \|",
               lambda: peak(lob_run(LOB5, 1))))

# The 3D run's table: "| P1 | **2.423** (2.420 – 2.475) | **0.917** (0.656 – 0.950) | 5.82 |".
LOB3D = "docs/data/lobovsky_3d_h300_l0_5mm_h100.csv"
for s in (1, 2, 3, 4):
    row3d = (rf"\| P{s} \| " + NUM + r" \(\d\.\d+ – \d\.\d+\) \| " + NUM +
             r" \(\d\.\d+ – \d\.\d+\) \| (\d\.\d+) \|")
    for g, derive in ((1, impact), (2, load), (3, peak)):
        CLAIMS.append(("docs/validation.md", (row3d, g), lambda s=s, d=derive: d(lob_run(LOB3D, s))))


# docs/decomposition.md's scaling tables: "| 1 rank × 2 threads, CG + Jacobi | 0.437 | 58.8 | 2.19× |",
# each row against its CSV row (ranks, threads, solver), the last column s/step of AMG on one
# rank over the row's. The strong table starts with the particle count, the study scene's has
# the solve share before the ratio.
def scaling_row(label):
    m = re.match(r"(\d) ranks?(?: × (\d) threads)?, (CG \+ \w+|hypre-amg)", label)
    solver = m.group(3).lower().replace("cg + ", "cg+")
    return dict(ranks=m.group(1), threads=m.group(2) or "1", solver=solver)


DECOMP = [  # (CSV, particles prefix of the row or None, the rows' labels, solve share column)
    ("docs/data/scaling_strong_openmp_2cores.csv", "115,456",
     ["1 rank × 2 threads, CG + Jacobi", "1 rank × 2 threads, CG + polynomial", "1 rank, hypre-amg",
      "2 ranks, hypre-amg"], False),
    ("docs/data/scaling_strong_2e5_openmp_2cores.csv", "203,256",
     ["1 rank × 2 threads, CG + Jacobi", "1 rank × 2 threads, CG + polynomial", "1 rank, hypre-amg",
      "2 ranks, hypre-amg"], False),
    ("docs/data/scaling_drop_cg_openmp_2cores.csv", None,
     ["1 rank × 2 threads, CG + Jacobi", "1 rank × 2 threads, CG + polynomial", "1 rank, hypre-amg",
      "1 rank, CG + Jacobi", "1 rank, CG + polynomial", "1 rank × 2 threads, CG + SGS",
      "1 rank, CG + SGS", "2 ranks, hypre-amg", "2 ranks, CG + Jacobi", "2 ranks, CG + polynomial",
      "2 ranks, CG + SGS (each rank's block)"], False),
    ("docs/data/scaling_full_drop_openmp_2cores.csv", None,
     ["1 rank × 2 threads, CG + Jacobi", "1 rank × 2 threads, CG + polynomial",
      "1 rank × 2 threads, CG + SGS (multicolour)", "1 rank, hypre-amg", "2 ranks, hypre-amg",
      "2 ranks, CG + Jacobi", "2 ranks, CG + polynomial", "2 ranks, CG + SGS (each rank's block)"],
     True),
]
for rel, particles, labels, share in DECOMP:
    amg = float(row(rel, **scaling_row("1 rank, hypre-amg"))["seconds_per_step"])
    for label in labels:
        head = (rf"\| {particles} " if particles else r"\n") + r"\| " + re.escape(label) + r" \| "
        tail = r"([\d.]+) \| ([\d.]+) \| " + (r"(\d+) % \| " if share else "") + r"([\d.]+)×? \|"
        data = row(rel, **scaling_row(label))
        derived = [lambda d=data: float(d["seconds_per_step"]), lambda d=data: float(d["iterations"])]
        if share:
            derived.append(lambda d=data: 100.0 * float(d["solve_share"]))
        derived.append(lambda d=data, a=amg: a / float(d["seconds_per_step"]))
        for g, derive in enumerate(derived):
            CLAIMS.append(("docs/decomposition.md", (head + tail, g + 1), derive))


# perf/README.md's baseline tables, a row per run ("| droplet_coarse_jacobi | 2 | 97027 | 484.26 |
# 4990.9 | 58 |": label, threads, particles, ms/step, ns/particle-step, CG iterations) against
# perf/baselines/openmp-2core.json and cuda-h200.json; the CPU's 7.0e5 tank (README, perf/README)
# and the study scene's 10-step benchmark (README) against theirs.
def runs(rel):
    with open(os.path.join(ROOT, rel)) as f:
        return json.load(f)


def bench(rel, label, key, scale=1.0):
    for e in runs(rel):
        if e["label"] == label:
            return e[key] if isinstance(e[key], dict) else scale * e[key]
    raise KeyError(f"{rel}: no run {label}")


for base in ("perf/baselines/openmp-2core.json", "perf/baselines/cuda-h200.json"):
    for e in runs(base):
        head = (r"\| " + re.escape(e["label"]) + rf" \| {e['concurrency']} \| {int(e['particles'])} "
                r"\| ([\d.]+) \| ([\d.]+) \| (\d+) \|")
        for g, key, scale in ((1, "seconds_per_step", 1e3), (2, "seconds_per_particle_step", 1e9),
                              (3, "cg_iterations_mean", 1.0)):
            CLAIMS.append(("perf/README.md", (head, g), lambda e=e, k=key, c=scale: c * e[k]))
CPU_BASE = "perf/baselines/openmp-2core.json"
for doc, pattern in (("perf/README.md", r"; ([\d.]+) s, `perf/baselines/openmp-2core\.json`"),
                     ("README.md", r"against ([\d.]+) s,\s+`perf/baselines/openmp-2core\.json`")):
    CLAIMS.append((doc, pattern, lambda: bench(CPU_BASE, "hydrostatic_3d_l0=0.0025",
                                               "seconds_per_step")))
CLAIMS.append(("README.md", r"10-step benchmark of the scene: (\d+) ns per\s+particle-step",
               lambda: bench(f"{H200}/bench.json", "droplet_full_jacobi",
                             "seconds_per_particle_step", 1e9)))


# perf/README.md's multigrid table ("| | | amg | 7 | 67.0 | 294.9 | 3040 | 288 |": CG iterations,
# solve and step ms, ns a particle-step, measured MiB) and README's per-step ratios, against
# docs/data/multigrid_cpu_2026-12-23.json; the set-up times against the cold first steps.
MG = "docs/data/multigrid_cpu_2026-12-23.json"
MG_ROWS = [("coarse drop | 97,027", f"droplet_coarse_{pc}", pc) for pc in ("jacobi", "polynomial", "amg")]
for l0, name, n in (("0.01", "10", "22,656"), ("0.005", "5", "115,456"), ("0.0025", "2.5", "704,256"),
                    ("0.002", "2", "1,296,260")):
    MG_ROWS += [(f"tank, l0 = {name} mm | {n}", f"hydrostatic_3d_l0={l0}_jacobi", "jacobi"),
                (f"tank, l0 = {name} mm | {n}", f"hydrostatic_3d_l0={l0}", "amg")]
for lead, label, pc in MG_ROWS:
    head = (r"\| " + re.escape(lead) + r" \| " + re.escape(pc) +
            r" \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| (\d+) \| (\d+) \|")
    for g, derive in ((1, lambda l=label: bench(MG, l, "cg_iterations_mean")),
                      (2, lambda l=label: 1e3 * bench(MG, l, "phases")["solve"]["seconds_per_step"]),
                      (3, lambda l=label: bench(MG, l, "seconds_per_step", 1e3)),
                      (4, lambda l=label: bench(MG, l, "seconds_per_particle_step", 1e9)),
                      (5, lambda l=label: bench(MG, l, "memory_measured_bytes", 2.0**-20))):
        CLAIMS.append(("perf/README.md", (head, g), derive))


def mg_step_ratio(scene):
    amg = "droplet_coarse_amg" if scene == "drop" else f"hydrostatic_3d_l0={scene}"
    jacobi = "droplet_coarse_jacobi" if scene == "drop" else amg + "_jacobi"
    return bench(MG, jacobi, "seconds_per_step") / bench(MG, amg, "seconds_per_step")


def mg_solve_ratio(scene):
    amg = "droplet_coarse_amg" if scene == "drop" else f"hydrostatic_3d_l0={scene}"
    jacobi = "droplet_coarse_jacobi" if scene == "drop" else amg + "_jacobi"
    return (bench(MG, jacobi, "phases")["solve"]["seconds_per_step"] /
            bench(MG, amg, "phases")["solve"]["seconds_per_step"])


RATIOS_MG = (r"\*\*Faster per step\*\*: ([\d.]+)× Jacobi at 2\.3e4, ([\d.]+)× at 1\.2e5, ([\d.]+)× at "
             r"7\.0e5, ([\d.]+)× at 1\.3e6\s+\(the solve alone ([\d.]+)×, ([\d.]+)×, ([\d.]+)×, ([\d.]+)×\); "
             r"the coarse drop ([\d.]+)× \(solve ([\d.]+)×\)")
for g, derive in enumerate([lambda s=s: mg_step_ratio(s) for s in ("0.01", "0.005", "0.0025", "0.002")] +
                           [lambda s=s: mg_solve_ratio(s) for s in ("0.01", "0.005", "0.0025", "0.002")] +
                           [lambda: mg_step_ratio("drop"), lambda: mg_solve_ratio("drop")]):
    CLAIMS.append(("perf/README.md", (RATIOS_MG, g + 1), derive))
for pattern, scene in ((r"1\.21× faster per step than Jacobi on the coarse drop", "drop"),
                       (r"and ([\d.]+)× on the 7e5-particle tank", "0.0025")):
    if scene == "drop":
        pattern = r"on two CPU cores ([\d.]+)× faster per step than Jacobi on the coarse drop"
    CLAIMS.append(("README.md", pattern, lambda s=scene: mg_step_ratio(s)))
SETUP = "docs/data/multigrid_setup_cpu_2026-12-23.jsonl"


def setup_s(deck, label):
    with open(os.path.join(ROOT, SETUP)) as f:
        for line in f:
            e = json.loads(line)
            if e["label"] == label and e["deck"].endswith(deck):
                return e["phases"]["assembly"]["seconds_per_step"]
    raise KeyError(label)


SETUP_TEXT = (r"\*\*Set-up\*\*: ([\d.]+) s on the coarse drop and ([\d.]+) s at 1\.2e5 particles \(the "
              r"first step's\s+assembly, ([\d.]+) and ([\d.]+) s, less Jacobi's, ([\d.]+) and ([\d.]+) s")
for g, derive in enumerate([
        lambda: setup_s("droplet_impact_coarse.toml", "setup_amg") - setup_s("droplet_impact_coarse.toml", "setup_jacobi"),
        lambda: setup_s("hydrostatic_3d.toml", "setup_amg") - setup_s("hydrostatic_3d.toml", "setup_jacobi"),
        lambda: setup_s("droplet_impact_coarse.toml", "setup_amg"),
        lambda: setup_s("hydrostatic_3d.toml", "setup_amg"),
        lambda: setup_s("droplet_impact_coarse.toml", "setup_jacobi"),
        lambda: setup_s("hydrostatic_3d.toml", "setup_jacobi")]):
    CLAIMS.append(("perf/README.md", (SETUP_TEXT, g + 1), derive))


# perf/README.md's multigrid-on-CUDA table (one H200, 2026-12-24).
MG_CUDA = "docs/data/multigrid-cuda-h200-2026-12-24/"
for scene, csv_name, stem in (("study scene, 5 steps \\(`run_benchmarks.py`\\)", "bench_droplet.csv", "droplet_full"),
                              ("coarse drop, 5 steps", "bench_droplet.csv", "droplet_coarse"),
                              ("hydrostatic 3D, l0 = 2.5 mm", "bench_l0_0.0025.csv", "hydrostatic_3d_l0=0.0025"),
                              ("hydrostatic 3D, l0 = 1.25 mm", "bench_l0_0.00125.csv", "hydrostatic_3d_l0=0.00125")):
    jacobi = stem + ("_jacobi" if stem.startswith("droplet") else "")
    amg = stem + "_amg"
    pattern = (r"\| " + scene + r" \| [\d,]+ \| ([\d.]+)(?: ns/particle-step)?, CG (\d+) \| ([\d.]+), CG (\d+) \| ([\d.]+) \|")
    rel = MG_CUDA + csv_name
    derive = [lambda r=rel, l=jacobi: 1e9 * float(row(r, label=l)["seconds_per_particle_step"]),
              lambda r=rel, l=jacobi: float(row(r, label=l)["cg_iterations_mean"]),
              lambda r=rel, l=amg: 1e9 * float(row(r, label=l)["seconds_per_particle_step"]),
              lambda r=rel, l=amg: float(row(r, label=l)["cg_iterations_mean"]),
              lambda r=rel, j=jacobi, m=amg: float(row(r, label=j)["seconds_per_particle_step"])
              / float(row(r, label=m)["seconds_per_particle_step"])]
    for g, d in enumerate(derive):
        CLAIMS.append(("perf/README.md", (pattern, g + 1), d))
STUDY_40 = (r"\| study scene, first 40 ms \(800 steps, 5 frames\) \| [\d,]+ \| ([\d.]+) s, CG ([\d.]+) \| "
            r"([\d.]+) s, CG ([\d.]+) \| ([\d.]+) \|")
for g, d in enumerate([lambda: log_wall_s(MG_CUDA + "study_jacobi_fused.log"),
                       lambda: cg_mean(MG_CUDA + "study_jacobi_fused_timeseries.csv"),
                       lambda: log_wall_s(MG_CUDA + "study_amg_fused.log"),
                       lambda: cg_mean(MG_CUDA + "study_amg_fused_timeseries.csv"),
                       lambda: log_wall_s(MG_CUDA + "study_jacobi_fused.log")
                       / log_wall_s(MG_CUDA + "study_amg_fused.log")]):
    CLAIMS.append(("perf/README.md", (STUDY_40, g + 1), d))
MG_README = MG_CUDA + "README.md"
for tag, group_wall, group_cg, group_crater in (("Jacobi, unfused", "study_jacobi_unfused", 0, 0),
                                                ("Jacobi, fused", "study_jacobi_fused", 0, 0),
                                                ("amg, unfused \\(dense accumulator\\)", "study_amg_unfused", 0, 0),
                                                ("amg, fused \\(hashed accumulator\\)", "study_amg_fused", 0, 0)):
    pattern = (r"\| " + tag + r" \| ([\d.]+) s \| ([\d.]+) \(\d+\) \| \d+ % \| \d+ % \| ([\d.]+) mm \|")
    for g, d in enumerate([lambda f=group_wall: log_wall_s(MG_CUDA + f + ".log"),
                           lambda f=group_wall: cg_mean(MG_CUDA + f + "_timeseries.csv"),
                           lambda f=group_wall: log_crater_mm(MG_CUDA + f + ".log")]):
        CLAIMS.append((MG_README, (pattern, g + 1), d))


for res in ("6", "8"):
    stem = MG_CUDA + f"crater_r{res}_amg"
    pattern = (r"\| R/l0 = " + res + r" \| [\d,]+ \| \d+ \| [\d.]+ s, CG [\d.]+ \| ([\d.]+) s, CG ([\d.]+) \| "
               r"[\d.]+ / ([\d.]+) mm \|")
    for g, d in enumerate([lambda f=stem: log_wall_s(f + ".log"),
                           lambda f=stem: cg_mean(f + "_timeseries.csv.gz"),
                           lambda f=stem: log_crater_mm(f + ".log")]):
        CLAIMS.append((MG_README, (pattern, g + 1), d))


for res in ("6", "8"):
    stem = MG_CUDA + f"crater_r{res}_amg"
    pattern = (r"\| " + res + r" \| [\d,]+ \| \d+ s \| ([\d.]+) s \| ([\d.]+) \| ([\d.]+) mm \| \+([\d.]+) % \|")
    for g, d in enumerate([lambda f=stem: log_wall_s(f + ".log"),
                           lambda f=stem: cg_mean(f + "_timeseries.csv.gz"),
                           lambda f=stem: log_crater_mm(f + ".log"),
                           lambda f=stem: 100 * (log_crater_mm(f + ".log") - 4.115) / 4.115]):
        CLAIMS.append(("docs/accuracy-cost.md", (pattern, g + 1), d))


def fused_ab(build, run):
    v = [float(l.split()[2]) for l in open(os.path.join(ROOT, "docs/data/cg_fused_ab_openmp_2026-12-24.txt"))
         if not l.startswith("#") and l.split()[:2] == [build, run]]
    return sorted(v)[len(v) // 2]


FUSED = (r"coarse drop ([\d.]+)\s+against ([\d.]+) ns, tank at l0 = 1 cm ([\d.]+) against ([\d.]+) \(")
for g, d in enumerate([lambda: fused_ab("new2", "droplet_impact_coarse_jacobi"),
                       lambda: fused_ab("old", "droplet_impact_coarse_jacobi"),
                       lambda: fused_ab("new2", "hydrostatic_3d_jacobi"),
                       lambda: fused_ab("old", "hydrostatic_3d_jacobi")]):
    CLAIMS.append(("perf/README.md", (FUSED, g + 1), d))


# docs/accuracy-cost.md's preconditioner rows of 2026-12-23.
ACC_PC = "docs/data/accuracy_cost_preconditioners_openmp_2026-12-23.csv"


def acc_pc(case, value, key, scale=1.0):
    return scale * float(row(ACC_PC, case=case, knob="preconditioner" if value != "defaults"
                             else "reference", value=value)[key])


ACC_TEXT = (r"hydrostatic ([\d.]+) with the multigrid, the new default, ([\d.]+)\s+Jacobi, ([\d.]+) "
            r"polynomial, ([\d.]+) SGS; dam break ([\d.]+) % with both; the coarse drop's 20 ms crater"
            r"\s+([\d.]+) mm with both")
for g, derive in enumerate([lambda: acc_pc("hydrostatic", "amg", "error"),
                            lambda: acc_pc("hydrostatic", "jacobi", "error"),
                            lambda: acc_pc("hydrostatic", "polynomial", "error"),
                            lambda: acc_pc("hydrostatic", "sgs", "error"),
                            lambda: acc_pc("dam_break", "amg", "error", 100.0),
                            lambda: acc_pc("drop", "amg", "crater_mm")]):
    CLAIMS.append(("docs/accuracy-cost.md", (ACC_TEXT, g + 1), derive))
ACC_COST = (r"hydrostatic ([\d.]+) in\s+([\d.]+) s against Jacobi's ([\d.]+) in ([\d.]+) s \(polynomial "
            r"([\d.]+), ([\d.]+) s; SGS ([\d.]+), ([\d.]+) s\); dam break ([\d.]+) in\s+([\d.]+) s against "
            r"([\d.]+) in ([\d.]+) s; coarse drop ([\d.]+) in ([\d.]+) s against ([\d.]+) in ([\d.]+) s")
ACC_COST_VALUES = []
for case, values in (("hydrostatic", ("amg", "jacobi", "polynomial", "sgs")), ("dam_break", ("amg", "jacobi")),
                     ("drop", ("amg", "jacobi"))):
    for v in values:
        ACC_COST_VALUES += [(case, v, "cg_iterations_mean"), (case, v, "wall_seconds")]
for g, (case, v, key) in enumerate(ACC_COST_VALUES):
    CLAIMS.append(("docs/accuracy-cost.md", (ACC_COST, g + 1), lambda c=case, v=v, k=key: acc_pc(c, v, k)))


# docs/architecture.md's phase-ratio table ("| one H200, da684d2 | coarse drop, 97 k | 1.004 | ...
# |": new over base, median per phase) against docs/data/architecture_phase_ratios.csv's rows of
# that machine, commit and scene.
ARCH = "docs/data/architecture_phase_ratios.csv"
PHASES = ("neighbours", "explicit", "assembly", "solve", "update", "step")
for label, scene_label, machine, commit, scene in (
        ("one H200, da684d2", "coarse drop, 97 k", "NVIDIA H200", "da684d2", "droplet_coarse_jacobi"),
        ("one H200, da684d2", "hydrostatic 3D, 7.0e5", "NVIDIA H200", "da684d2",
         "hydrostatic_3d_l0=0.0025"),
        ("one H100, 89f0dbf (2026-12-22, 2 runs each)", "coarse drop, 97 k", "NVIDIA H100 80GB HBM3",
         "89f0dbf", "droplet_coarse_jacobi"),
        ("one H100, 89f0dbf", "hydrostatic 3D, 7.0e5", "NVIDIA H100 80GB HBM3", "89f0dbf",
         "hydrostatic_3d_l0=0.0025"),
        ("one H100, 89f0dbf", "study scene, 9.0e5", "NVIDIA H100 80GB HBM3", "89f0dbf",
         "droplet_study_jacobi"),
        ("2 cores OpenMP, 1500630 (the neighbour loop)", "coarse drop", "2-core build machine",
         "1500630", "droplet_coarse_jacobi"),
        ("2 cores OpenMP, 1500630", "hydrostatic 3D, 2.3e4", "2-core build machine", "1500630",
         "hydrostatic_3d_l0=0.01"),
        ("2 cores OpenMP, da684d2", "coarse drop", "2-core build machine", "da684d2",
         "droplet_coarse_jacobi"),
        ("2 cores OpenMP, da684d2", "hydrostatic 3D", "2-core build machine", "da684d2",
         "hydrostatic_3d_l0=0.01"),
        ("2 cores OpenMP, 1757817 against cc51b5e", "coarse drop, jacobi", "2-core build machine",
         "1757817", "droplet_coarse_jacobi"),
        ("2 cores OpenMP, 1757817 against cc51b5e", "coarse drop, polynomial", "2-core build machine",
         "1757817", "droplet_coarse_polynomial")):
    head = r"\| " + re.escape(label) + r" \| " + re.escape(scene_label) + r" \| "
    pattern = head + r" \| ".join([r"([\d.]+)"] * len(PHASES)) + r" \|"
    for g, phase in enumerate(PHASES):
        CLAIMS.append(("docs/architecture.md", (pattern, g + 1),
                       lambda m=machine, c=commit, sc=scene, ph=phase:
                       float(row(ARCH, machine=m, new_commit=c, scene=sc, phase=ph)["ratio"])))
CLAIMS.append(("docs/architecture.md", r"89f0dbf \(2026-12-22, (\d) runs each\)",
               lambda: float(row(ARCH, new_commit="89f0dbf", phase="step")["runs_each"])))


# docs/models.md's static-drop table ("| 2D, R/l0 = 10 | balanced | 305 | 7.92 ± 0.11 Pa | 7.28 Pa |
# +8.8 % | ≤ 2.5 mm/s | 42.2 s |") and mode-2 table ("| 2D deck as shipped | 0.1 | 0.3079 s |
# 0.3063 s | +0.5 % | 0 of 1,245 | 9.2 s |"), each row against its row of the CSVs that
# docs/measure_models.py writes (2026-12-22, 2-core OpenMP, 477c6d4), and the prose's figures.
MSTATIC = "docs/data/models_static_drop_openmp.csv"
MOSC = "docs/data/models_oscillating_drop_openmp.csv"
SIGNED = r"([+−]\d+\.\d+)"


def mfig(rel, key, scale=1.0, **match):
    return lambda: scale * float(row(rel, **match)[key])


for case, force in (("2D, R/l0 = 10", "balanced"), ("2D, R/l0 = 20", "balanced"),
                    ("3D, R/l0 = 8", "balanced"), ("3D, R/l0 = 12", "balanced"),
                    ("2D, R/l0 = 10", "csf"), ("2D, R/l0 = 20", "csf"), ("3D, R/l0 = 8", "csf"),
                    ("3D, R/l0 = 12", "csf")):
    pattern = (r"\n\| " + re.escape(case) + rf" \| {force} \| ([\d,]+) \| ([\d.]+) ± ([\d.]+) Pa \| "
               r"([\d.]+) Pa \| " + SIGNED + r" % \| ≤ ([\d.]+) mm/s \| ([\d.]+) s \|")
    for g, key in enumerate(("particles", "inner_pressure_Pa", "scatter_Pa", "laplace_Pa",
                             "error_percent", "rms_speed_max_mm_s", "wall_s")):
        CLAIMS.append(("docs/models.md", (pattern, g + 1), mfig(MSTATIC, key, case=case, force=force)))
RATIOS = (r"On the R/l0 = 20 disc the\s+balanced force's frame-to-frame scatter is (\d+)× and its"
          r"\s+spurious currents (\d+)× smaller than CSF's[^;]*; on the R/l0 = 10 disc (\d+)× and "
          r"(\d+)×")
for g, case, key in ((1, "2D, R/l0 = 20", "scatter_Pa"), (2, "2D, R/l0 = 20", "rms_speed_max_mm_s"),
                     (3, "2D, R/l0 = 10", "scatter_Pa"), (4, "2D, R/l0 = 10", "rms_speed_max_mm_s")):
    CLAIMS.append(("docs/models.md", (RATIOS, g),
                   lambda c=case, k=key: float(row(MSTATIC, case=c, force="csf")[k]) /
                   float(row(MSTATIC, case=c, force="balanced")[k])))
OSC_ROWS = ("2D deck as shipped", "3D deck as shipped (R/l0 = 10)", "3D, R/l0 = 8", "3D, R/l0 = 12",
            "3D, R/l0 = 8, radius 3.0", "2D, csf (the previous default)", "3D, csf (R/l0 = 10)")
for label in OSC_ROWS:
    pattern = (r"\n\| " + re.escape(label) + r" \| ([\d.]+) \| ([\d.]+) s[^|]* \| ([\d.]+) s \| " +
               SIGNED + r" % \| (\d+) of ([\d,]+) \| ([\d.]+) s \|")
    for g, key in enumerate(("mu_Pa_s", "period_s", "rayleigh_damped_s", "error_percent", "shed",
                             "first_fluid", "wall_s")):
        CLAIMS.append(("docs/models.md", (pattern, g + 1), mfig(MOSC, key, run=label)))
for label in ("3D, R/l0 = 8", "3D, csf (R/l0 = 10)"):
    pattern = (r"\n\| " + re.escape(label) + r" \| [\d.]+ \| [\d.]+ s \(half-period estimates "
               r"([\d.]+)–([\d.]+) s")
    for g, key in ((1, "half_period_estimates_min_s"), (2, "half_period_estimates_max_s")):
        CLAIMS.append(("docs/models.md", (pattern, g), mfig(MOSC, key, run=label)))
R3 = "3D, R/l0 = 8, radius 3.0"
pattern = r"\| 3D, R/l0 = 8, radius 3\.0 \| [\d.]+ \| [\d.]+ s over (\d+) half-periods \(first period ([\d.]+) s"
CLAIMS.append(("docs/models.md", (pattern, 1), lambda: float(row(MOSC, run=R3)["crossings"]) - 1))
CLAIMS.append(("docs/models.md", (pattern, 2), mfig(MOSC, "first_period_s", run=R3)))
# README's test list and the Kondo section quote the shipped decks' periods.
CLAIMS.append(("README.md", r"mode-2 period against Rayleigh's: " + SIGNED + " %, " + SIGNED + " %",
               mfig(MOSC, "error_percent", run=OSC_ROWS[0])))
CLAIMS.append(("README.md", (r"mode-2 period against Rayleigh's: " + SIGNED + " %, " + SIGNED + " %",
                             2), mfig(MOSC, "error_percent", run=OSC_ROWS[1])))
CLAIMS.append(("docs/models.md", r"The curvature model's drop, same deck and method: ([\d.]+) s",
               mfig(MOSC, "period_s", run=OSC_ROWS[1])))
CLAIMS.append(("docs/models.md", r"The curvature model's drop, same deck and method: [\d.]+ s \(" +
               SIGNED + " %\)", mfig(MOSC, "error_percent", run=OSC_ROWS[1])))
# The prose after the mode-2 table, in the order it quotes them.
D0, D1 = "deformation_first_peak_mm2", "deformation_last_03s_peak_mm2"
U5R3 = "prose: 3D, R/l0 = 8, u = (5x, -2.5y, -2.5z), radius 3.0"
U5R4 = "prose: 3D, R/l0 = 8, u = (5x, -2.5y, -2.5z), radius 4.0"
PROSE = [  # (pattern, [(key, the row's run label), ...] in group order)
    (r"do not fall monotonically with R/l0 \(8: " + SIGNED + r" %, 10: " + SIGNED + r" %, 12: " +
     SIGNED + r" %\)",
     [("error_percent", "3D, R/l0 = 8"), ("error_percent", OSC_ROWS[1]),
      ("error_percent", "3D, R/l0 = 12")]),
    (r"largest excursion in the last\s+0\.3 s is ([\d.]+) mm² against ([\d.]+) mm² in the first"
     r"\s+0\.1 s \(radius 3\.0: ([\d.]+) against ([\d.]+) mm², (\d+)\s+particles shed\)",
     [(D1, "3D, R/l0 = 8"), (D0, "3D, R/l0 = 8"), (D1, R3), (D0, R3), ("shed", R3)]),
    (r"At 10 and\s+12 it decays \(([\d.]+) and ([\d.]+) mm² in the last 0\.3 s against ([\d.]+)"
     r" and ([\d.]+) mm²\)",
     [(D1, OSC_ROWS[1]), (D1, "3D, R/l0 = 12"), (D0, OSC_ROWS[1]), (D0, "3D, R/l0 = 12")]),
    (r"half-period estimates ([\d.]+)–([\d.]+) s at R/l0 = 10, ([\d.]+)–([\d.]+) s\s+at 12\)",
     [("half_period_estimates_min_s", OSC_ROWS[1]), ("half_period_estimates_max_s", OSC_ROWS[1]),
      ("half_period_estimates_min_s", "3D, R/l0 = 12"),
      ("half_period_estimates_max_s", "3D, R/l0 = 12")]),
    (r"mode grows too \(2D: ([\d.]+) mm² in the last 0\.3 s against ([\d.]+) mm²; 3D: ([\d.]+)"
     r" against ([\d.]+) mm², while\s+the balanced 2D drop decays to ([\d.]+) from ([\d.]+) mm²\)",
     [(D1, OSC_ROWS[5]), (D0, OSC_ROWS[5]), (D1, OSC_ROWS[6]), (D0, OSC_ROWS[6]),
      (D1, OSC_ROWS[0]), (D0, OSC_ROWS[0])]),
    (r"R/l0 = 8 period is " + SIGNED + r" % with\s+radius 4\.0 \(decaying: ([\d.]+) mm² at the end "
     r"against ([\d.]+) mm²\) and " + SIGNED + r" % with radius 3\.0 \(growing:\s+([\d.]+) against "
     r"([\d.]+) mm², (\d+) particles shed",
     [("error_percent", U5R4), (D1, U5R4), (D0, U5R4), ("error_percent", U5R3), (D1, U5R3),
      (D0, U5R3), ("shed", U5R3)]),
]
for pattern, keys in PROSE:
    for g, (key, label) in enumerate(keys):
        CLAIMS.append(("docs/models.md", (pattern, g + 1), mfig(MOSC, key, run=label)))
CLAIMS.append(("docs/models.md", r"counts a first crossing at\s+(0\.\d+) s",
               lambda: float(row(MOSC, run=OSC_ROWS[6])["zero_crossings_s"].split()[0])))


def quoted_as_python(quoted):
    """A quoted figure as Python formats it: thousands separators dropped, the minus sign ASCII."""
    return quoted.replace(",", "").replace("−", "-")

# docs/validation-core.md's residual-column table ("| τ | 0.56 | ... |", then the measured H and
# the a/20 and a/40 gauges at those τ) against docs/data/martin_moyce1952_column_height.csv and
# docs/data/dam_break_column_height_openmp.csv (linear in τ between the gauge's rows), and the
# largest differences the text quotes.
MM_H = "docs/data/martin_moyce1952_column_height.csv"
DB_H = "docs/data/dam_break_column_height_openmp.csv"


def column_height(key, tau):
    r = table(DB_H)
    t = [float(x["tau"]) for x in r]
    for k in range(1, len(t)):
        if t[k] >= tau:
            a, b = float(r[k - 1][key]), float(r[k][key])
            return a + (tau - t[k - 1]) / (t[k] - t[k - 1]) * (b - a)
    raise KeyError(f"{DB_H}: tau {tau} beyond the run")


def worst_height_difference(key):
    return max(abs(column_height(key, float(m["tau"])) - float(m["H"])) for m in table(MM_H)
               if float(m["tau"]) <= 2.7)


TAUS = (0.56, 1.08, 1.46, 1.84, 2.00, 2.21, 2.70)
for label, derive in (("measured H", lambda tau: float(row(MM_H, tau=f"{tau:.2f}")["H"])),
                      ("mpsk, l0 = a/20", lambda tau: column_height("H_a20", tau)),
                      ("l0 = a/40", lambda tau: column_height("H_a40", tau))):
    pattern = r"\n\| " + re.escape(label) + r" \| " + r" \| ".join([r"([\d.]+)"] * len(TAUS)) + r" \|"
    for g, tau in enumerate(TAUS):
        CLAIMS.append(("docs/validation-core.md", (pattern, g + 1), lambda d=derive, t=tau: d(t)))
DRAIN = r"by up to ([\d.]+) of its initial height at a/20 and ([\d.]+) at a/40"
CLAIMS.append(("docs/validation-core.md", (DRAIN, 1), lambda: worst_height_difference("H_a20")))
CLAIMS.append(("docs/validation-core.md", (DRAIN, 2), lambda: worst_height_difference("H_a40")))


# docs/validation-core.md's quiet-start table: each variant's row against
# docs/data/quiet_start_hydrostatic_3d_openmp.csv (docs/measure_quiet_start.py).
QS = "docs/data/quiet_start_hydrostatic_3d_openmp.csv"
QS_ROWS = (("shipped deck (standard source", "standard"), ("standard source, γ = 0.05", "standard_gamma0.05"),
           ("Kondo & Koshizuka's source", "kondo2011"), ("standard source, 0.9 l0 hard core", "standard_collision"),
           ("mixed source (τ = 0.2 s) alone", "mixed"), ("mixed source with the hard core", "mixed_collision"),
           ("quiet settings (`inputs", "quiet"), ("quiet settings after 1 s of settling", "quiet_settled"),
           ("quiet settings with water's compressibility", "quiet_compressible"),
           ("quiet settings re-measured", "quiet_rerun"), ("quiet settings with `surface_depth", "quiet_surface_depth"),
           ("shipped deck with `surface_depth", "standard_surface_depth"),
           ("quiet settings with particle shifting", "quiet_shifting"),
           ("shipped deck with particle shifting", "standard_shifting"),
           ("shipped deck at half the spacing", "standard_half_dt1e-3"),
           ("quiet settings at half the spacing", "quiet_half"),
           ("error-compensating source on the shipped deck", "standard_ecs"),
           ("quiet settings, error-compensating source in place", "quiet_ecs"),
           ("quiet settings, error-compensating source, half", "quiet_ecs_half"),
           ("shipped deck with the higher-order Laplacian's shape", "standard_hl"),
           ("quiet settings with the higher-order Laplacian's shape", "quiet_hl"),
           ("quiet settings, higher-order Laplacian and `surface_depth = 0.5` (the same", "quiet_surface_depth_hl"),
           ("quiet settings, higher-order Laplacian, half", "quiet_hl_half"),
           ("quiet settings, `surface_depth = 0.5`, half", "quiet_surface_depth_half"),
           ("quiet settings, higher-order Laplacian and `surface_depth = 0.5`, half", "quiet_surface_depth_hl_half"))
QS_COLS = [(w, k) for w in ("0.5", "1.0") for k in ("bottom_ratio", "rms_error_rho_g_H", "max_speed_sqrt_g_l0")]
for label, variant in QS_ROWS:
    number = r"([\d.]+)(?: √\(g l0\))?"
    pattern = r"\n\| " + re.escape(label) + r"[^|]*\| " + r" \| ".join([number] * 7) + r" \|"
    for g, (start, key) in enumerate(QS_COLS):
        CLAIMS.append(("docs/validation-core.md", (pattern, g + 1),
                       lambda v=variant, st=start, k=key: float(row(QS, variant=v, window_start_s=st)[k])))
    CLAIMS.append(("docs/validation-core.md", (pattern, 7),
                   lambda v=variant: float(row(QS, variant=v, window_start_s="0.5")["cg_mean"])))
POOL_KE = "docs/data/pool_kinetic_energy_coarse_openmp.csv"


def pool_at_contact(key, percent_of_drop=True):
    r = table(POOL_KE)[-1]
    return 100.0 * float(r[key]) / float(r["drop_kinetic_J"]) if percent_of_drop else float(r[key])


CLAIMS += [
    ("docs/validation-core.md", r"largest speed reads ([\d.]+) and", lambda: float(row(QS, variant="quiet_shifting", window_start_s="0.5")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"largest speed reads [\d.]+ and ([\d.]+) √", lambda: float(row(QS, variant="quiet_shifting", window_start_s="1.0")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"stays as loud \(([\d.]+) √", lambda: float(row(QS, variant="standard_shifting", window_start_s="0.5")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"bottom comes within 1 % \(([\d.]+) over 0\.5", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="0.5")["bottom_ratio"])),
    ("docs/validation-core.md", r"RMS under\s+3 % \(([\d.]+)\)", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="0.5")["rms_error_rho_g_H"])),
    ("docs/validation-core.md", r"largest speed\s+([\d.]+) √\(g l0\) against", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="0.5")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"√\(g l0\) against ([\d.]+), growing", lambda: float(row(QS, variant="quiet_rerun", window_start_s="0.5")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"growing to ([\d.]+) over 1–2 s", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="1.0")["max_speed_sqrt_g_l0"])),
    ("docs/validation-core.md", r"bottom drifts to ([\d.]+)", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="1.0")["bottom_ratio"])),
    ("docs/validation-core.md", r"and the RMS to ([\d.]+)\.", lambda: float(row(QS, variant="quiet_surface_depth", window_start_s="1.0")["rms_error_rho_g_H"])),
    ("docs/validation.md", r"leaves the pool ([\d.]+) % of the\s+drop's", lambda: pool_at_contact("settled_pool_kinetic_J")),
    ("docs/validation.md", r"at 4\.5 ms against ([\d.]+) %", lambda: pool_at_contact("pool_kinetic_J")),
    ("docs/validation.md", r"largest pool speed ([\d.]+) against", lambda: pool_at_contact("settled_pool_max_speed", False)),
    ("docs/validation.md", r"largest pool speed [\d.]+ against ([\d.]+) m/s", lambda: pool_at_contact("pool_max_speed", False)),
    ("docs/validation-core.md", r"meets the drop with ([\d.]+) % of its", lambda: pool_at_contact("settled_pool_kinetic_J")),
    ("docs/validation-core.md", r"kinetic energy\s+instead of ([\d.]+) %", lambda: pool_at_contact("pool_kinetic_J")),
    ("docs/validation.md", r"the crater it digs is the same: ([\d.]+) mm", lambda: log_crater_mm("docs/data/crater_coarse_settled_openmp.log")),
]
# docs/models.md: the Kondo drops released from a settled start (2026-12-24).
KSL = "docs/data/kondo_oscillating_drops_settle_logs_2026-12-24.txt"
KSC = "docs/data/kondo_oscillating_drops_settled_openmp_2026-12-24.csv"


def settle_log(dim, pattern):
    text = open(os.path.join(ROOT, KSL)).read()
    part = text if dim is None else text.split("# 2D:")[1 if dim == 2 else 0]
    return float(re.search(pattern, part, re.M).group(1))


CLAIMS += [
    ("docs/models.md", r"stays at\s+([\d.]+) m/s in 3D", lambda: settle_log(3, r"last tenth ([\d.]+) m/s")),
    ("docs/models.md", r"0\.095 m/s\) and ([\d.]+) m/s in 2D", lambda: settle_log(2, r"last tenth ([\d.]+) m/s")),
    ("docs/models.md", r"domain from ([\d.]+) s on", lambda: settle_log(None, r"first removal .* t = ([\d.]+) s$")),
    ("docs/models.md", r"\((\d+)\s+of its \d+ particles removed", lambda: settle_log(3, r"(\d+) fluid particles left")),
    ("docs/models.md", r"of its (\d+) particles removed", lambda: settle_log(3, r"settled (\d+) particles")),
    ("docs/models.md", r"D = ([\d.]+) R² at t = 0", lambda: float(row(KSC, case="2d_kondo_pair_settled", time_s="0.0000")["deformation_over_R2"])),
]
SETTLE_LOG = "docs/data/quiet_start_settle_logs.txt"


def settle_floor(k):
    with open(os.path.join(ROOT, SETTLE_LOG)) as f:
        return [float(x) for x in re.findall(r"\(([\d.]+) sqrt\(g l0\)\)", f.read())][k]


CLAIMS.append(("docs/validation-core.md", r"settling itself ends\s+at ([\d.]+) √\(g l0\)", lambda: settle_floor(0)))
CLAIMS.append(("docs/validation-core.md", r"quiet settings \(([\d.]+) with the standard source\)", lambda: settle_floor(1)))
for prose, variant in ((r"window to\s+window, ", "standard"), (r"\(mixed alone: ", "mixed"),
                       (r"quiet settings hold steady \(", "quiet"), (r"A settled start is not quieter: ", "quiet_settled")):
    pattern = prose + r"([\d.]+),\s+([\d.]+),?\s+(?:and\s+)?([\d.]+)"
    for g, start in enumerate(("0.1", "0.5", "1.0")):
        CLAIMS.append(("docs/validation-core.md", (pattern, g + 1),
                       lambda v=variant, st=start: float(row(QS, variant=v, window_start_s=st)["max_speed_sqrt_g_l0"])))


# perf/README.md's filtered-prolongator A/B ("| coarse drop | 97,027 | 0.674 → 0.422 | 7.0 → 7.0 |
# 11.1 → 9.0 | 288 → 241 |"): set-up (cold less warm assembly), warm CG iterations, warm solve a
# cycle, the cold run's measured peak; means of the two repetitions.
FILTER = "docs/data/amg_filtered_openmp_2026-12-24.jsonl"


def filter_ab(scene, variant, what):
    with open(os.path.join(ROOT, FILTER)) as f:
        recs = [json.loads(line) for line in f]

    def runs_of(kind):
        return [r for r in recs if r["label"].startswith(f"{variant}_{kind}_{scene}_")]

    def mean(v):
        return sum(v) / len(v)
    cold, warm = runs_of("cold"), runs_of("warm")
    if what == "setup":
        return (mean([r["phases"]["assembly"]["seconds_per_step"] for r in cold]) -
                mean([r["phases"]["assembly"]["seconds_per_step"] for r in warm]))
    if what == "it":
        return mean([r["cg_iterations_mean"] for r in warm])
    if what == "cycle":
        return 1e3 * mean([r["phases"]["solve"]["seconds_per_step"] / r["cg_iterations_mean"]
                           for r in warm])
    return cold[0]["memory_measured_bytes"] / 2**20


for lead, scene in (("coarse drop | 97,027", "drop"), ("tank, l0 = 5 mm | 115,456", "simulation.l0=0.005"),
                    ("tank, l0 = 2.5 mm | 704,256", "simulation.l0=0.0025"),
                    ("tank, l0 = 2 mm | 1,296,260", "simulation.l0=0.002")):
    pat = (r"\| " + re.escape(lead) + r" \| ([\d.]+) → ([\d.]+) \| ([\d.]+) → ([\d.]+) \| ([\d.]+) → ([\d.]+) \| "
           r"(\d+) → (\d+) \|")
    for g, (variant, what) in enumerate([(v, w) for w in ("setup", "it", "cycle", "memory")
                                         for v in ("unfiltered", "filtered")]):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda s=scene, v=variant, w=what: filter_ab(s, v, w)))


# perf/README.md's tables of the hierarchy followed through sorts and removals (one H200,
# 2026-12-24): wall, CG mean, builds, their seconds and the crater, from each run's log.
FOLLOW = "docs/data/multigrid-follow-h200-2026-12-24/"


def log_figure(rel, what):
    with open(os.path.join(ROOT, FOLLOW + rel)) as f:
        text = f.read()
    found = {"wall": r" in ([\d.]+) s wall", "cg": r"CG iterations mean ([\d.]+)",
             "builds": r"built (\d+) times", "seconds": r"built \d+ times in ([\d.]+) s",
             "crater": r"crater: maximum depth ([\d.]+) mm"}[what]
    return float(re.search(found, text).group(1))


for lead, log in (("rebuilt at sorts and removals (main at b603ffb) | 48", "study_rebuilt_console.txt"),
                  ("**followed (now)** | 47", "study_followed.log"),
                  ("followed, rebuilt too past 110 extra iterations", "study_followed_amortized110.log"),
                  ("followed, filter 0.3 | ", "study_followed_theta0.3.log"),
                  ("followed, filter 0.3, past 110 extra iterations | 47", "study_followed_theta0.3_amortized110.log"),
                  ("followed, unfiltered, past 110 extra iterations", "study_followed_unfiltered_amortized110.log"),
                  ("rebuilt at sorts and removals (main at b603ffb) | 20", "crater_r8_rebuilt.log"),
                  ("**followed (now)** | 19", "crater_r8_followed.log"),
                  ("followed, past 110 extra iterations (none fired: the same computation)",
                   "crater_r8_followed_amortized110.log"),
                  ("followed, filter 0.3, past 110 extra iterations | 18", "crater_r8_followed_theta0.3_amortized110.log")):
    # the lead may end inside the wall figure (two tables share the row names): match from its start
    head, _, digits = lead.partition(" | ")
    pat = (r"\| " + re.escape(head) + r" \| (" + re.escape(digits) + r"[\d.]*) s \| ([\d.]+) \| (\d+) \| ([\d.]+) s \| ([\d.]+) mm \|")
    for g, what in enumerate(("wall", "cg", "builds", "seconds", "crater")):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda r=log, w=what: log_figure(r, w)))


ACC = "docs/accuracy-cost.md"
CLAIMS += [
    (ACC, r"R/l0 = 8\ntook ([\d.]+) s \(CG", lambda: log_figure("crater_r8_followed.log", "wall")),
    (ACC, r"took [\d.]+ s \(CG ([\d.]+), crater", lambda: log_figure("crater_r8_followed.log", "cg")),
    (ACC, r"CG [\d.]+, crater ([\d.]+) mm, \+3", lambda: log_figure("crater_r8_followed.log", "crater")),
    (ACC, r"crater [\d.]+ mm, (\+[\d.]+) %\)", lambda: 100 * (log_figure("crater_r8_followed.log", "crater") / 4.115 - 1)),
    (ACC, r"and ([\d.]+) s with the hierarchy rebuilt", lambda: log_figure("crater_r8_rebuilt.log", "wall")),
    (ACC, r"sort and removal as on main at b603ffb \(([\d.]+) mm\)", lambda: log_figure("crater_r8_rebuilt.log", "crater")),
]


# docs/validation.md's crater spread across solver settings (one H200, 2026-12-24).
R5 = ["study_rebuilt_console.txt", "study_followed.log", "study_followed_amortized110.log",
      "study_followed_theta0.3.log", "study_followed_theta0.3_amortized110.log",
      "study_followed_unfiltered_amortized110.log"]
R8 = ["crater_r8_rebuilt.log", "crater_r8_followed.log", "crater_r8_followed_theta0.3_amortized110.log"]


def spread(logs):
    d = [log_figure(r, "crater") for r in logs]
    return min(d), max(d), max(d) - min(d), 100 * (max(d) - min(d)) / (sum(d) / len(d))


for lead, logs in (("| 5 | 6 |", R5), ("| 8 | 3 |", R8)):
    pat = (re.escape(lead) + r" ([\d.]+)–([\d.]+) mm \| ([\d.]+) mm \(([\d.]+) %\) \| "
           r"(\+[\d.]+) to (\+[\d.]+) % \|")
    for g in range(4):
        CLAIMS.append(("docs/validation.md", (pat, g + 1), lambda l=logs, k=g: spread(l)[k]))
    for g, k in ((5, 0), (6, 1)):
        CLAIMS.append(("docs/validation.md", (pat, g), lambda l=logs, k=k: 100 * (spread(l)[k] / 4.115 - 1)))


# perf/README.md's host refit of the multigrid's cost (2026-12-24, fourth session).
COST = "docs/data/amg_cost_openmp_2026-12-24/"


def cost_run(file, label):
    with open(os.path.join(ROOT, COST + file)) as f:
        return {r["label"]: r for r in json.load(f)}[label]


def cg_per_iteration(file, label):
    r = cost_run(file, label)
    return r["phases"]["solve"]["seconds_per_step"] / r["cg_iterations_mean"] / r["particles"]


SCENES = (("bench_drop.json", "droplet_coarse"), ("bench_l0_0.005.json", "hydrostatic_3d_l0=0.005"),
          ("bench_l0_0.0025.json", "hydrostatic_3d_l0=0.0025"))
pat = r"A multigrid iteration costs ([\d.]+), ([\d.]+) and\n  ([\d.]+) Jacobi iterations"
for g, (f, l) in enumerate(SCENES):
    CLAIMS.append(("perf/README.md", (pat, g + 1),
                   lambda f=f, l=l: cg_per_iteration(f, l + "_amg") / cg_per_iteration(f, l + "_jacobi")))
pat = r"Per step the multigrid is ([\d.]+)×, ([\d.]+)× and ([\d.]+)× faster than Jacobi"
for g, (f, l) in enumerate(SCENES):
    CLAIMS.append(("perf/README.md", (pat, g + 1),
                   lambda f=f, l=l: cost_run(f, l + "_jacobi")["seconds_per_particle_step"] /
                   cost_run(f, l + "_amg")["seconds_per_particle_step"]))
DROP_AMG = cost_run("bench_drop.json", "droplet_coarse_amg")
pat = r"(\d+) of its (\d+) ns per particle-step\n    are outside the solve"
CLAIMS += [
    ("perf/README.md", (pat, 1), lambda: 1e9 * (DROP_AMG["seconds_per_step"] - DROP_AMG["phases"]["solve"]["seconds_per_step"]) / DROP_AMG["particles"]),
    ("perf/README.md", (pat, 2), lambda: 1e9 * DROP_AMG["seconds_per_particle_step"]),
]

# perf/README.md's per-kernel table of a row's writes shared by a warp (2026-12-24, fifth
# session): ms per step from each call's kernel report.
LANES = "docs/data/row-lanes-2026-12-24/"


def kernel_ms(rel, kernel, nth=0):
    with open(os.path.join(ROOT, LANES + rel)) as f:
        hits = re.findall(r"kernel " + re.escape(kernel) + r"\s+([\d.]+) ms per step", f.read())
    return float(hits[nth])


for lead, kernel in (("neighbour lists' compaction (`compactPairs`)", "mpsk::Neighbours::compactPairs"),
                     ("PPE rows (`fillRows`)", "mpsk::PPE::fillRows"),
                     ("pair search (`gatherPairs`)", "mpsk::Neighbours::gatherPairs"),
                     ("Iribe's gradient", "mpsk::Operators::iribeGradient"),
                     ("fine-level SpMV (25.9 a step)", "KokkosSparse::spmv<NoTranspose,Dynamic>")):
    pat = r"\| " + re.escape(lead) + r" \| ([\d.]+) \| ([\d.]+) \| ([\d.]+)"
    for g, rel in enumerate(("h100_call1_main_kernels_study.txt", "h200_call2_alllanes_kernels_study_old.txt",
                             "h200_call2_alllanes_kernels_study_new.txt")):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda r=rel, k=kernel: kernel_ms(r, k)))
# The host's pair search, new against main (the kernel reports at the end of the A/B file).
CLAIMS += [
    ("perf/README.md", r"the search took ([\d.]+) against", lambda: kernel_ms("openmp_ab_2threads.txt", "mpsk::Neighbours::gatherPairs", 0)),
    ("perf/README.md", r"the search took [\d.]+ against ([\d.]+) ms", lambda: kernel_ms("openmp_ab_2threads.txt", "mpsk::Neighbours::gatherPairs", 1)),
]


# perf/README.md's finest residuals (2026-12-24, sixth session, one H200): kernel reports, the
# benchmark records and the runs' last lines.
FINE = "docs/data/fine-residual-2026-12-24/"


def fine_ms(rel, kernel):
    return kernel_ms("../fine-residual-2026-12-24/" + rel, kernel)


def fine_bench(label, key):
    with open(os.path.join(ROOT, FINE + "h200_call1_bench_study_" + label + ".json")) as f:
        return json.load(f)[key]


def fine_log(rel, pattern, nth=0):
    with open(os.path.join(ROOT, FINE + rel)) as f:
        return float(re.findall(pattern, f.read())[nth])


WALL = r"in ([\d.]+) s wall"
DEPTH = r"maximum depth ([\d.]+) mm"
FINE_ROW = r"\| the fine matrix's products \(16\.6 cycle \+ 9\.3 CG a step\) \| ([\d.]+) \| ([\d.]+) \+ ([\d.]+) \| ([\d.]+) \+ ([\d.]+) \|"
DINV_ROW = r"\| D\^-1 \(and the rounded values\) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|"
STEP_ROW = r"\| a step \(`mpsk_bench`\) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|"
MEM_ROW = r"\| device memory measured \(GB\) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|"
KK = "KokkosSparse::spmv<NoTranspose,Dynamic>"
FR = "mpsk::Amg::fineResidual"
CLAIMS += [
    ("perf/README.md", (FINE_ROW, 1), lambda: fine_ms("h200_call1_kernels_study_landed.txt", KK)),
    ("perf/README.md", (FINE_ROW, 2), lambda: fine_ms("h200_call1_kernels_study_double.txt", FR)),
    ("perf/README.md", (FINE_ROW, 3), lambda: fine_ms("h200_call1_kernels_study_double.txt", KK)),
    ("perf/README.md", (FINE_ROW, 4), lambda: fine_ms("h200_call1_kernels_study_single.txt", FR)),
    ("perf/README.md", (FINE_ROW, 5), lambda: fine_ms("h200_call1_kernels_study_single.txt", KK)),
    ("perf/README.md", (DINV_ROW, 1), lambda: fine_ms("h200_call1_kernels_study_landed.txt", "mpsk::Preconditioner::inverseDiagonal")),
    ("perf/README.md", (DINV_ROW, 2), lambda: fine_ms("h200_call1_kernels_study_double.txt", "mpsk::Preconditioner::inverseDiagonal")),
    ("perf/README.md", (DINV_ROW, 3), lambda: fine_ms("h200_call1_kernels_study_single.txt", "mpsk::Amg::singleValues")),
    ("perf/README.md", r"Kokkos Kernels' ([\d.]+) ms, mpsk's", lambda: fine_ms("h200_call1_kernels_study_landed.txt", KK) / 25.9),
    ("perf/README.md", r"mpsk's ([\d.]+) in double", lambda: fine_ms("h200_call1_kernels_study_double.txt", FR) / 16.6),
    ("perf/README.md", r"and ([\d.]+) in single precision,", lambda: fine_ms("h200_call1_kernels_study_single.txt", FR) / 16.6),
    ("perf/README.md", r"With 16 lanes a row it took ([\d.]+) ms", lambda: fine_ms("h200_call3_kernels_study_lanes16.txt", FR)),
    ("perf/README.md", r"and with 8\n([\d.]+) \(call 3", lambda: fine_ms("h200_call3_kernels_study_lanes8.txt", FR)),
    ("perf/README.md", r"\| landed \| ([\d.]+) s, ([\d.]+) s \|", lambda: fine_log("h200_call1_output.txt", WALL, 0)),
    ("perf/README.md", (r"\| landed \| ([\d.]+) s, ([\d.]+) s \|", 2), lambda: fine_log("h200_call2_study2_landed.log", WALL)),
    ("perf/README.md", r"\| own product, double \| ([\d.]+) s \| ([\d.]+) \| ([\d.]+) mm", lambda: fine_log("h200_call2_study2_double.log", WALL)),
    ("perf/README.md", (r"\| own product, double \| ([\d.]+) s \| ([\d.]+) \| ([\d.]+) mm", 3), lambda: fine_log("h200_call2_study2_double.log", DEPTH)),
    ("perf/README.md", r"\| own product, single \(the CUDA default\) \| ([\d.]+) s, ([\d.]+) s \| [\d.]+ \| ([\d.]+) mm", lambda: fine_log("h200_call1_output.txt", WALL, 1)),
    ("perf/README.md", (r"\| own product, single \(the CUDA default\) \| ([\d.]+) s, ([\d.]+) s \| [\d.]+ \| ([\d.]+) mm", 2), lambda: fine_log("h200_call2_study2_single.log", WALL)),
    ("perf/README.md", (r"\| own product, single \(the CUDA default\) \| ([\d.]+) s, ([\d.]+) s \| [\d.]+ \| ([\d.]+) mm", 3), lambda: fine_log("h200_call2_study2_single.log", DEPTH)),
    ("perf/README.md", r"\| landed \| [\d.]+ s, [\d.]+ s \| [\d.]+ \| ([\d.]+) mm", lambda: fine_log("h200_call2_study2_landed.log", DEPTH)),
    ("perf/README.md", r"23 ms \(736 steps\) in\n([\d.]+) s, CG", lambda: fine_log("h200_call1_crater_r8_single.log", WALL)),
    ("perf/README.md", r"s, CG ([\d.]+) a step, crater [\d.]+ mm \(\+4\.2 %", lambda: fine_log("h200_call1_crater_r8_single.log", r"CG iterations mean ([\d.]+)")),
    ("perf/README.md", r"a step, crater ([\d.]+) mm \(\+4\.2 %", lambda: fine_log("h200_call1_crater_r8_single.log", DEPTH)),
]
CLAIMS += [
    ("docs/accuracy-cost.md", r"R/l0 = 8 took ([\d.]+) s \(CG [\d.]+, crater [\d.]+ mm, \+4\.2 %\): 0\.73", lambda: fine_log("h200_call1_crater_r8_single.log", WALL)),
    ("docs/accuracy-cost.md", r"R/l0 = 8 took [\d.]+ s \(CG ([\d.]+), crater [\d.]+ mm, \+4\.2 %\): 0\.73", lambda: fine_log("h200_call1_crater_r8_single.log", r"CG iterations mean ([\d.]+)")),
    ("docs/accuracy-cost.md", r"R/l0 = 8 took [\d.]+ s \(CG [\d.]+, crater ([\d.]+) mm, \+4\.2 %\): 0\.73", lambda: fine_log("h200_call1_crater_r8_single.log", DEPTH)),
    ("docs/accuracy-cost.md", r"\+4\.2 %\): ([\d.]+)× the fourth session", lambda: fine_log("h200_call1_crater_r8_single.log", WALL) / 196.09),
    ("docs/accuracy-cost.md", r"first 40 ms at R/l0 = 5 in ([\d.]+) s", lambda: fine_log("h200_call1_output.txt", WALL, 1)),
]
for g, label in enumerate(("landed", "double", "single")):
    CLAIMS.append(("perf/README.md", (STEP_ROW, g + 1), lambda l=label: 1e3 * fine_bench(l, "seconds_per_step")))
    CLAIMS.append(("perf/README.md", (MEM_ROW, g + 1), lambda l=label: 1e-9 * fine_bench(l, "memory_measured_bytes")))


# docs/validation.md's settled pool (one H100, 2026-12-24): each table row against its run's log
# ("| 5 | settled | 0.1904 % | ... | 23.57 s | 42.6 s | 11.4 | 4.394 mm (18.10 ms) | +6.8 % | 12 |").
SETTLED = "docs/data/crater-settled-h100-2026-12-24/"


def settled_log(name, pattern):
    call = 3 if name.startswith("r8") else 2
    with open(os.path.join(ROOT, SETTLED + f"h100_call{call}_{name}.log")) as f:
        return float(re.search(pattern, f.read()).group(1))


for r in (4, 5, 6, 8):
    for start, name in (("lattice", f"r{r}"), ("settled", f"r{r}s")):
        ROW = (rf"\| {r} \| {start} \| ([\d.]+) % \|[^|]*\| ([\d.]+) s \| ([\d.]+) s \| ([\d.]+) \| "
               rf"([\d.]+) mm \(([\d.]+) ms\) \| ([+−-][\d.]+) % \| (\d+) \|")
        CLAIMS += [
            ("docs/validation.md", (ROW, 1), lambda n=name: settled_log(n, r"at most ([\d.]+) %")),
            ("docs/validation.md", (ROW, 2), lambda n=name: settled_log(n, r"in ([\d.]+) s wall")),
            ("docs/validation.md", (ROW, 3), lambda n=name: (lambda m, s: 60 * m + s)(
                settled_log(n, r"real\t(\d+)m"), settled_log(n, r"real\t\d+m([\d.]+)s"))),
            ("docs/validation.md", (ROW, 4), lambda n=name: settled_log(n, r"CG iterations mean ([\d.]+)")),
            ("docs/validation.md", (ROW, 5), lambda n=name: settled_log(n, r"maximum depth ([\d.]+) mm")),
            ("docs/validation.md", (ROW, 6), lambda n=name: 1e3 * settled_log(n, r"maximum depth [\d.]+ mm at t = ([\d.]+) s")),
            ("docs/validation.md", (ROW, 7), lambda n=name: 100 * (settled_log(n, r"maximum depth ([\d.]+) mm") / 4.115 - 1)),
            ("docs/validation.md", (ROW, 8), lambda n=name: settled_log(n, r"(\d+) fluid particles left") if "left the domain" in open(os.path.join(ROOT, SETTLED + f"h100_call{3 if n.startswith('r8') else 2}_{n}.log")).read() else 0),
        ]
    SPEED = rf"\| {r} \| settled \| [\d.]+ % \| ([\d.]+) m/s \(([\d.]+) √\(g l0\)\)"
    CLAIMS += [
        ("docs/validation.md", (SPEED, 1), lambda n=f"r{r}s": settled_log(n, r"last tenth ([\d.]+) m/s")),
        ("docs/validation.md", (SPEED, 2), lambda n=f"r{r}s": settled_log(n, r"m/s \(([\d.]+) sqrt")),
    ]


# perf/README.md's roof (2026-12-24, seventh session, one H100): the benchmark records of call 1.
def settled_bench(which, key):
    with open(os.path.join(ROOT, SETTLED + f"h100_call1_bench_{which}.json")) as f:
        return json.load(f)[key]


YARD = r"\| `mpsk_bench`'s copy kernel \(Kokkos 3\.4, RangePolicy, `a\(i\) = b\(i\)`\) \| ([\d.]+) \| ([\d.]+) \|"
DEEP = r"\| `Kokkos::deep_copy` \(cudaMemcpy on the device\) \| ([\d.]+) \| ([\d.]+) \|"
READ = r"\| a read-only sum \(Kokkos 3\.4 reduction\) \| ([\d.]+) \| ([\d.]+) \|"
for pattern, key in ((YARD, "copy_bandwidth"), (DEEP, "deep_copy_bandwidth"), (READ, "read_bandwidth")):
    CLAIMS += [
        ("perf/README.md", (pattern, 1), lambda k=key: settled_bench("study", k) / 1e9),
        ("perf/README.md", (pattern, 2), lambda k=key: settled_bench("tank", k) / 1e9),
    ]
CLAIMS += [
    ("perf/README.md", r"The tank's SpMV moved ([\d.]+) GB/s", lambda: settled_bench("tank", "spmv_bandwidth") / 1e9),
    ("perf/README.md", r"the study scene's SpMV, ([\d.]+) GB/s, is at", lambda: settled_bench("study", "spmv_bandwidth") / 1e9),
    ("perf/README.md", r"GB/s, is at ([\d.]+) of\ncudaMemcpy", lambda: settled_bench("study", "spmv_bandwidth") / settled_bench("study", "deep_copy_bandwidth")),
    ("perf/README.md", r"The kernel reaches ([\d.]+) of the vendor's copy", lambda: settled_bench("study", "copy_bandwidth") / settled_bench("study", "deep_copy_bandwidth")),
    ("perf/README.md", r"40 ms \(800 steps, 4 ms frames\): ([\d.]+) s, CG", lambda: fine_log("../crater-settled-h100-2026-12-24/h100_call1_output.txt", WALL, 2)),
    ("perf/README.md", r"`mpsk_bench`, 20 steps: ([\d.]+) ms a step", lambda: 1e3 * settled_bench("study", "seconds_per_step")),
    ("perf/README.md", r"([\d.]+) ns per particle-step, 8\.1 iterations", lambda: 1e9 * settled_bench("tank", "seconds_per_particle_step")),
]


# docs/accuracy-cost.md's settled-pool rows: the same logs.
for r in (4, 5, 6, 8):
    for start, name in (("lattice", f"r{r}"), ("settled", f"r{r}s")):
        AC = (rf"\| {r} \| {start} \| [\d,]+ \| [^|]+ \| ([\d.]+) s \| ([\d.]+) s \| ([\d.]+) \| "
              rf"([\d.]+) % \| ([\d.]+) mm \|")
        CLAIMS += [
            ("docs/accuracy-cost.md", (AC, 1), lambda n=name: settled_log(n, r"in ([\d.]+) s wall")),
            ("docs/accuracy-cost.md", (AC, 3), lambda n=name: settled_log(n, r"CG iterations mean ([\d.]+)")),
            ("docs/accuracy-cost.md", (AC, 4), lambda n=name: settled_log(n, r"at most ([\d.]+) %")),
            ("docs/accuracy-cost.md", (AC, 5), lambda n=name: settled_log(n, r"maximum depth ([\d.]+) mm")),
        ]


# perf/README.md's 9.15e6 tank (call 5).
def tank_phase(rel, what):
    with open(os.path.join(ROOT, SETTLED + rel)) as f:
        r = json.load(f)
    solve = r["phases"]["solve"]["seconds_per_step"]
    return {"outside": 1e9 * (r["seconds_per_step"] - solve) / r["particles"],
            "iteration": 1e9 * solve / r["cg_iterations_mean"] / r["particles"],
            "step": 1e9 * r["seconds_per_particle_step"], "cg": r["cg_iterations_mean"],
            "gb": r["memory_measured_bytes"] / 1e9, "est": r["memory_estimated_bytes"] / 1e9,
            "kb": r["memory_measured_bytes"] / r["particles"] / 1e3}[what]


T1 = "h100_call5_bench_tank1mm.json"
T125 = "h100_call1_bench_tank.json"
TANK = r"particle-step \(4\.8e6: ([\d.]+), \+7 %\), CG ([\d.]+) \(([\d.]+)\), ([\d.]+) ns per particle and iteration \(([\d.]+)\),\n  ([\d.]+) ns outside the solve \(([\d.]+)\), ([\d.]+) GB of device memory \(estimate ([\d.]+) GB\), ([\d.]+) KB a"
CLAIMS += [
    ("perf/README.md", r"\(9,152,260 particles, call 5\)\*\*: ([\d.]+) ns per", lambda: tank_phase(T1, "step")),
    ("perf/README.md", (TANK, 1), lambda: tank_phase(T125, "step")),
    ("perf/README.md", (TANK, 2), lambda: tank_phase(T1, "cg")),
    ("perf/README.md", (TANK, 3), lambda: tank_phase(T125, "cg")),
    ("perf/README.md", (TANK, 4), lambda: tank_phase(T1, "iteration")),
    ("perf/README.md", (TANK, 5), lambda: tank_phase(T125, "iteration")),
    ("perf/README.md", (TANK, 6), lambda: tank_phase(T1, "outside")),
    ("perf/README.md", (TANK, 7), lambda: tank_phase(T125, "outside")),
    ("perf/README.md", (TANK, 8), lambda: tank_phase(T1, "gb")),
    ("perf/README.md", (TANK, 9), lambda: tank_phase(T1, "est")),
    ("perf/README.md", (TANK, 10), lambda: tank_phase(T1, "kb")),
    ("perf/README.md", r"\(`gatherPairs`\) ([\d.]+), the PPE", lambda: kernel_ms("../crater-settled-h100-2026-12-24/h100_call5_kernels_tank1mm.txt", "mpsk::Neighbours::gatherPairs")),
    ("perf/README.md", r"rows ([\d.]+) \(`fillRows`\)", lambda: kernel_ms("../crater-settled-h100-2026-12-24/h100_call5_kernels_tank1mm.txt", "mpsk::PPE::fillRows")),
]


# perf/README.md's half-cutoff cells (call 7).
C7 = "../crater-settled-h100-2026-12-24/h100_call7_"
GP = r"\| study scene, `gatherPairs` \(kernel report, ms a step\) \| ([\d.]+) \| ([\d.]+) \|"
STEP7 = r"\(4,838,660 particles\): a step \| ([\d.]+) ms \| ([\d.]+) ms \|"
OUT7 = r"\| the tank outside the solve \(ns per particle-step\) \| ([\d.]+) \| ([\d.]+) \|"
MEM7 = r"\| the tank's device memory \| ([\d.]+) GB \| ([\d.]+) GB \|"
for g, v in ((1, "main"), (2, "subcells")):
    CLAIMS += [
        ("perf/README.md", (GP, g), lambda v=v: kernel_ms(C7 + f"k_study_{v}.txt", "mpsk::Neighbours::gatherPairs")),
        ("perf/README.md", (STEP7, g), lambda v=v: 1e3 * tank_phase(f"h100_call7_b_tank_{v}.json", "step") * 4838660e-9),
        ("perf/README.md", (OUT7, g), lambda v=v: tank_phase(f"h100_call7_b_tank_{v}.json", "outside")),
        ("perf/README.md", (MEM7, g), lambda v=v: tank_phase(f"h100_call7_b_tank_{v}.json", "gb")),
    ]

# perf/README.md's device memory and the half cells on both cards (2026-12-25).
MEM = "docs/data/memory-and-rebuilds-2026-12-25/"


def mem_log(name, pattern, nth=0):
    with open(os.path.join(ROOT, MEM + name)) as f:
        return float(re.findall(pattern, f.read())[nth])


def mem_bench(name, what):
    with open(os.path.join(ROOT, MEM + name)) as f:
        r = json.load(f)
    solve = r["phases"]["solve"]["seconds_per_step"]
    return {"outside": 1e9 * (r["seconds_per_step"] - solve) / r["particles"],
            "step": 1e9 * r["seconds_per_particle_step"], "ms": 1e3 * r["seconds_per_step"],
            "cg": r["cg_iterations_mean"], "gb": r["memory_measured_bytes"] / 1e9,
            "est": r["memory_estimated_bytes"] / 1e9,
            "b": r["memory_measured_bytes"] / r["particles"]}[what]


BUILDS = r"built \d+ times in ([\d.]+) s"
CLAIMS += [
    ("perf/README.md", r"the study scene's bench ([\d.]+) ms a step \(", lambda: mem_bench("h200_call1_bench_study.json", "ms")),
    ("perf/README.md", r"a step \(([\d.]+) ns outside the solve\); the hydrostatic", lambda: mem_bench("h200_call1_bench_study.json", "outside")),
    ("perf/README.md", r"\(9,152,260 particles\) ([\d.]+) ns per particle-step, CG", lambda: mem_bench("h200_call1_bench_tank1mm.json", "step")),
    ("perf/README.md", r"CG 8\.7, \*\*([\d.]+) ns outside the solve\*\*", lambda: mem_bench("h200_call1_bench_tank1mm.json", "outside")),
    ("perf/README.md", r"the study's 40 ms in ([\d.]+) s \(CG 11\.6\), R/l0", lambda: mem_log("h200_call1_study40.log", WALL)),
    ("perf/README.md", r"23 ms in ([\d.]+) s \(CG 13\.2\)\. On the H100", lambda: mem_log("h200_call2_r8.log", WALL)),
    ("perf/README.md", r"\| study scene, 40 ms \| [\d.]+ s, CG [\d.]+ \| ([\d.]+) s, CG", lambda: mem_log("h100_call5_study40.log", WALL)),
    ("perf/README.md", r"\| study scene, 40 ms \| [\d.]+ s, CG [\d.]+ \| [\d.]+ s, CG ([\d.]+)", lambda: mem_log("h100_call5_study40.log", r"CG iterations mean ([\d.]+)")),
    ("perf/README.md", r"\| R/l0 = 8, 23 ms \| [\d.]+ s, CG [\d.]+ \| ([\d.]+) s, CG", lambda: mem_log("h100_call5_r8.log", WALL)),
    ("perf/README.md", r"\| study bench, a step \| [\d.]+ ms \| ([\d.]+) ms", lambda: mem_bench("h100_call4_bench_study.json", "ms")),
    ("perf/README.md", r"\| tank 9\.15e6, ns per particle-step \| [\d.]+ \| ([\d.]+) \|", lambda: mem_bench("h100_call4_bench_tank1mm.json", "step")),
    ("perf/README.md", r"\| tank 9\.15e6, outside the solve \| [\d.]+ ns \| ([\d.]+) ns", lambda: mem_bench("h100_call4_bench_tank1mm.json", "outside")),
    ("perf/README.md", r"call 6\): ([\d.]+) s against 133\.15", lambda: mem_log("h100_call6_r8.log", WALL)),
    ("perf/README.md", r"\(the builds ([\d.]+) against 6\.34 s\)", lambda: mem_log("h100_call6_r8.log", BUILDS)),
    ("perf/README.md", r"\(the builds 6\.92 against ([\d.]+) s\)", lambda: mem_log("h100_call5_r8.log", BUILDS)),
    ("perf/README.md", r"6\.34 s\), CG 13\.3, crater ([\d.]+) mm", lambda: mem_log("h100_call6_r8.log", DEPTH)),
    ("perf/README.md", r"`mpsk check`'s estimate, ([\d.]+) GB, is", lambda: mem_bench("h100_call6_bench_tank1mm.json", "est")),
    ("perf/README.md", r"GB, is ([\d.]+)× the final measurement", lambda: mem_bench("h100_call6_bench_tank1mm.json", "est") / mem_bench("h100_call6_bench_tank1mm.json", "gb")),
    ("perf/README.md", r"peaks at ([\d.]+) GB with the passes", lambda: mem_bench("host_b21cf83_tank125.json", "gb")),
    ("perf/README.md", r"with the passes \(([\d,]+) B a particle", lambda: mem_bench("host_b21cf83_tank125.json", "b")),
    ("perf/README.md", r"and at\n([\d.]+) GB with the blocks \(([\d,]+) B", lambda: mem_bench("host_08c0eb9_tank125.json", "gb")),
    ("perf/README.md", (r"and at\n([\d.]+) GB with the blocks \(([\d,]+) B", 2), lambda: mem_bench("host_08c0eb9_tank125.json", "b")),
    ("perf/README.md", r"study 11\.6 → ([\d.]+), R/l0", lambda: mem_log("h200_call3_study40.log", r"CG iterations mean ([\d.]+)")),
    ("perf/README.md", r"R/l0 = 8 13\.2 → ([\d.]+)\)", lambda: mem_log("h200_call3_r8.log", r"CG iterations mean ([\d.]+)")),
    ("perf/README.md", r"both runs took longer: 38\.49 → ([\d.]+) s", lambda: mem_log("h200_call3_study40.log", WALL)),
    ("perf/README.md", r"s and 130\.59 → ([\d.]+) s\.", lambda: mem_log("h200_call3_r8.log", WALL)),
]
for label, rec in (("d29a63b \\(call 1\\) \\| H200", "h200_call1_bench_tank1mm.json"),
                   ("\\+ the pair search's scratch in passes \\(call 3\\) \\| H200", "h200_call3_bench_tank1mm.json"),
                   ("\\+ the single values after the products \\(7fab99d, call 4\\) \\| H100", "h100_call4_bench_tank1mm.json"),
                   ("\\+ the coarse operator in row blocks \\(08c0eb9, call 6\\) \\| H100", "h100_call6_bench_tank1mm.json")):
    ROW = r"\| " + label + r" \| ([\d.]+) GB \| ([\d,]+) B \|"
    CLAIMS += [
        ("perf/README.md", (ROW, 1), lambda r=rec: mem_bench(r, "gb")),
        ("perf/README.md", (ROW, 2), lambda r=rec: mem_bench(r, "b")),
    ]


# perf/README.md's tank at 1.0e7 particles on one H100 (2026-12-25, third session, call 5).
H100_TANK = "docs/data/tank-scaling-h100-2026-12-25/"


def h100_bench(label):
    with open(os.path.join(ROOT, H100_TANK + "bench_" + label + ".json")) as f:
        r = json.load(f)
    solve = r["phases"]["solve"]["seconds_per_step"]
    return [1e9 * r["seconds_per_particle_step"], r["cg_iterations_mean"],
            1e9 * solve / r["particles"] / r["cg_iterations_mean"],
            1e9 * (r["seconds_per_step"] - solve) / r["particles"], r["memory_measured_bytes"] / 1e9,
            r["memory_measured_bytes"] / r["particles"] / 1e3, r["memory_estimated_bytes"] / 1e9]


def h100_log(rel, pattern):
    with open(os.path.join(ROOT, H100_TANK + rel)) as f:
        return float(re.search(pattern, f.read()).group(1))


for lead, label in (("tank l0 = 5 mm | 115,456", "tank_0.005"),
                    ("tank l0 = 0.2/208 m | 10,243,840", "tank_0.0009615384615384616"),
                    ("study scene's bench | 898,485", "study")):
    pat = (r"\| " + re.escape(lead) + r" \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) ns \| "
           r"([\d.]+) GB \(([\d.]+) KB\) \| ([\d.]+) GB \|")
    for g in range(7):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda l=label, g=g: h100_bench(l)[g]))
for lead, log in (("study scene, 40 ms (800 steps, 4 ms frames)", "study40.log"),
                  ("R/l0 = 8, 23 ms (736 steps)", "r8.log")):
    pat = r"\| " + re.escape(lead) + r" \| ([\d.]+) s, CG ([\d.]+), crater ([\d.]+) mm"
    for g, what in enumerate((WALL, r"CG iterations mean ([\d.]+)", DEPTH)):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda r=log, w=what: h100_log(r, w)))


# docs/models.md's higher-order Laplacian on hydrostatic_2d (the regression test's lines).
HL2D = "docs/data/hydrostatic_2d_higher_order_openmp_2026-12-25.txt"


def hl2d(laplacian, what):
    with open(os.path.join(ROOT, HL2D)) as f:
        line = next(l for l in f if l.startswith(f"hydrostatic 2D (cg, {laplacian} Laplacian)"))
    return float(re.search(what + r" ([\d.]+)", line).group(1))


HL2D_TEXT = (r"the bottom reads\s+([\d.]+) of the head against ([\d.]+) with the standard one and "
             r"the profile's RMS ([\d.]+) against\s+([\d.]+), but the largest speed ([\d.]+) "
             r"against ([\d.]+) m/s")
for g, (lap, what) in enumerate((("higher_order", r"\(H - z\) ="), ("standard", r"\(H - z\) ="),
                                 ("higher_order", "RMS error"), ("standard", "RMS error"),
                                 ("higher_order", "max speed"), ("standard", "max speed"))):
    CLAIMS.append(("docs/models.md", (HL2D_TEXT, g + 1), lambda l=lap, w=what: hl2d(l, w)))


# perf/README.md's tank series on one H200 with 25765f6 (2026-12-25, third session).
HL_H200 = "docs/data/higher-order-laplacian-2026-12-25/h200_call6/"


def hl_h200(rel, g):
    with open(os.path.join(ROOT, HL_H200 + rel)) as f:
        r = json.load(f)
    solve = r["phases"]["solve"]["seconds_per_step"]
    return [1e9 * r["seconds_per_particle_step"], r["cg_iterations_mean"],
            1e9 * (r["seconds_per_step"] - solve) / r["particles"],
            r["memory_measured_bytes"] / 1e9][g]


for lead, rel, cols in (("tank l0 = 5 mm, pass 1 | 115,456", "bench_tank_0.005_a.json", 3),
                        ("tank l0 = 5 mm, pass 2 | 115,456", "bench_tank_0.005_b.json", 3),
                        ("tank l0 = 2.5 mm | 704,256", "bench_tank_0.0025.json", 3),
                        ("tank l0 = 1.25 mm | 4,838,660", "bench_tank_0.00125.json", 4),
                        ("tank l0 = 0.2/208 m | 10,243,840", "bench_tank_0.0009615384615384616.json", 4)):
    pat = r"\| " + re.escape(lead) + r" \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) ns \|(?: ([\d.]+) GB)?"
    for g in range(cols):
        CLAIMS.append(("perf/README.md", (pat, g + 1), lambda r=rel, g=g: hl_h200(r, g)))


# docs/accuracy-cost.md's table of the whole reduced study of 2026-12-25 (8c69e2b): every row's
# error, run time and CG mean against the CSV, found after the table's heading.
ACC_25 = "docs/data/accuracy_cost_openmp_2026-12-25.csv"
ACC_25_HEAD = r"## The table of 2026-12-25 \(generated from accuracy_cost_openmp_2026-12-25\.csv\)[\s\S]*?"
if os.path.exists(os.path.join(ROOT, ACC_25)):
    for r in table(ACC_25):
        if r["exit_code"] != "0" or r["error"] in ("", "nan"):
            continue
        lead = ACC_25_HEAD + r"\| " + re.escape(f"{r['case']} | {r['knob']} | {r['value']}") + r" \| "
        pattern = lead + r"([\d.]+) \| [\d.-]+ \| ([\d.]+) \| [\d.-]+ \| [\d.-]+ \| ([\d.-]+) \|"
        for g, key in enumerate(("error", "run_seconds", "cg_iterations_mean")):
            if r[key] in ("", "-"):
                continue
            CLAIMS.append((ACC, (pattern, g + 1), lambda r=r, k=key: float(r[k])))


def acc25(case, knob, value, key):
    return float(row(ACC_25, case=case, knob=knob, value=value)[key])


def acc25_ratio(case, knob, value, key="run_seconds"):
    return acc25(case, knob, value, key) / acc25(case, "reference", "defaults", key)


def acc25_drop_spread():
    rows = [r for r in table(ACC_25) if r["case"] == "drop" and r["knob"] not in ("reference", "preconditioner")]
    ref = acc25("drop", "reference", "defaults", "crater_mm")
    moved = [abs(float(r["crater_mm"]) - ref) for r in rows]
    hist = [float(r["history_error"]) for r in rows]
    return min(moved), max(moved), min(hist), max(hist)


if os.path.exists(os.path.join(ROOT, ACC_25)):
    HL = "laplacian", "higher_order"
    CLAIMS += [
        (ACC, r"rows\): (\d+) runs in [\d,]+ s, every row", lambda: len(table(ACC_25))),
        (ACC, r"rows\): \d+ runs in ([\d,]+) s, every row", lambda: sum(float(r["wall_seconds"]) for r in table(ACC_25))),
        (ACC, r"hydrostatic error: ([\d.]+)\n  against", lambda: acc25("hydrostatic", *HL, "error")),
        (ACC, r"hydrostatic error: [\d.]+\n  against ([\d.]+) at", lambda: acc25("hydrostatic", "reference", "defaults", "error")),
        (ACC, r"against [\d.]+ at ([\d.]+)× the time; the dam break's front", lambda: acc25_ratio("hydrostatic", *HL)),
        (ACC, r"the dam break's front error ([\d.]+) against", lambda: acc25("dam_break", *HL, "error")),
        (ACC, r"the dam break's front error [\d.]+ against ([\d.]+) at", lambda: acc25("dam_break", "reference", "defaults", "error")),
        (ACC, r"the dam break's front error [\d.]+ against [\d.]+ at ([\d.]+)×", lambda: acc25_ratio("dam_break", *HL)),
        (ACC, r"\(CG ([\d.]+) against [\d.]+\); Poiseuille", lambda: acc25("dam_break", *HL, "cg_iterations_mean")),
        (ACC, r"\(CG [\d.]+ against ([\d.]+)\); Poiseuille", lambda: acc25("dam_break", "reference", "defaults", "cg_iterations_mean")),
        (ACC, r"Poiseuille as before \(([\d.]+): the channel", lambda: acc25("poiseuille", *HL, "error")),
        (ACC, r"the coarse drop's crater ([\d.]+) mm against [\d.]+ at", lambda: acc25("drop", *HL, "crater_mm")),
        (ACC, r"the coarse drop's crater [\d.]+ mm against ([\d.]+) at", lambda: acc25("drop", "reference", "defaults", "crater_mm")),
        (ACC, r"mm against [\d.]+ at\n  ([\d.]+)× \(CG", lambda: acc25_ratio("drop", *HL)),
        (ACC, r"× \(CG ([\d.]+) against [\d.]+\)\.", lambda: acc25("drop", *HL, "cg_iterations_mean")),
        (ACC, r"× \(CG [\d.]+ against ([\d.]+)\)\.", lambda: acc25("drop", "reference", "defaults", "cg_iterations_mean")),
        (ACC, r"`surface_depth = 0\.5`\*\*: hydrostatic ([\d.]+) \(it", lambda: acc25("hydrostatic", "surface_depth", "0.5", "error")),
        (ACC, r"docs/validation-core\.md\), dam break\n  ([\d.]+), the coarse", lambda: acc25("dam_break", "surface_depth", "0.5", "error")),
        (ACC, r"the coarse drop's crater ([\d.]+) mm, all at", lambda: acc25("drop", "surface_depth", "0.5", "crater_mm")),
        (ACC, r"all at ([\d.]+)–[\d.]+× the time", lambda: min(acc25_ratio(c, "surface_depth", "0.5") for c in ("hydrostatic", "dam_break", "drop"))),
        (ACC, r"all at [\d.]+–([\d.]+)× the time", lambda: max(acc25_ratio(c, "surface_depth", "0.5") for c in ("hydrostatic", "dam_break", "drop"))),
        (ACC, r"compensating source\*\*: hydrostatic ([\d.]+), [\d.]+×", lambda: acc25("hydrostatic", "source", "ecs", "error")),
        (ACC, r"compensating source\*\*: hydrostatic [\d.]+, ([\d.]+)×", lambda: acc25("hydrostatic", "source", "ecs", "error") / acc25("hydrostatic", "reference", "defaults", "error")),
        (ACC, r"the dam break stops at step\n  (\d+) with", lambda: float(re.search(r"step (\d+)", row(ACC_25, case="dam_break", knob="source", value="ecs")["note"]).group(1))),
        (ACC, r"as the mixed source does at step (\d+)", lambda: float(re.search(r"step (\d+)", row(ACC_25, case="dam_break", knob="source", value="mixed")["note"]).group(1))),
        (ACC, r"the coarse drop's crater ([\d.]+) mm at [\d.]+×\.", lambda: acc25("drop", "source", "ecs", "crater_mm")),
        (ACC, r"the coarse drop's crater [\d.]+ mm at ([\d.]+)×\.", lambda: acc25_ratio("drop", "source", "ecs")),
        (ACC, r"\((\d+) particles more than the points inside R\)", lambda: acc25("drop", "fill", "volume", "particles") - acc25("drop", "reference", "defaults", "particles")),
        (ACC, r"inside R\) reads ([\d.]+) mm at", lambda: acc25("drop", "fill", "volume", "crater_mm")),
        (ACC, r"reads [\d.]+ mm at\n  ([\d.]+)× the time", lambda: acc25_ratio("drop", "fill", "volume")),
        (ACC, r"moves by ([\d.]+)–[\d.]+ mm with the knobs", lambda: acc25_drop_spread()[0]),
        (ACC, r"moves by [\d.]+–([\d.]+) mm with the knobs", lambda: acc25_drop_spread()[1]),
        (ACC, r"histories lie ([\d.]+)–[\d.]+ of the reference's", lambda: acc25_drop_spread()[2]),
        (ACC, r"histories lie [\d.]+–([\d.]+) of the reference's", lambda: acc25_drop_spread()[3]),
        (ACC, r"\|P − σ/R\| / \(σ/R\) is ([\d.]+) \(the", lambda: acc25("laplace", "model", "kondo2007", "error")),
        (ACC, r"mode-2\n  period reads ([\d.]+) from Rayleigh's", lambda: acc25("oscillation", "model", "kondo2007", "error")),
        (ACC, r"the same run on one thread \(round-off only\) reads ([\d.]+)",
         lambda: float(row("docs/data/accuracy_cost_kondo_oscillation_1thread_2026-12-25.csv", case="oscillation", knob="model")["error"])),
        (ACC, r"at R/l0 = 10, against ([\d.]+) with the curvature", lambda: acc25("oscillation", "reference", "defaults", "error")),
        (ACC, r"hydrostatic reference takes ([\d.]+) CG iterations", lambda: acc25("hydrostatic", "reference", "defaults", "cg_iterations_mean")),
        (ACC, r"a step instead of ([\d.]+), and its error", lambda: float(row("docs/data/accuracy_cost_openmp.csv", case="hydrostatic", knob="reference")["cg_iterations_mean"])),
        (ACC, r"and its error reads ([\d.]+)\n  \(", lambda: acc25("hydrostatic", "reference", "defaults", "error")),
        (ACC, r"\n  \(([\d.]+) then\)", lambda: float(row("docs/data/accuracy_cost_openmp.csv", case="hydrostatic", knob="reference")["error"])),
        (ACC, r"the dam break's error is unchanged \(([\d.]+)\)", lambda: float(row("docs/data/accuracy_cost_openmp.csv", case="dam_break", knob="reference")["error"])),
        (ACC, r"and the coarse drop's crater too\n  \(([\d.]+) mm, to the digit\)", lambda: float(row("docs/data/accuracy_cost_openmp.csv", case="drop", knob="reference")["crater_mm"])),
    ]


# perf/README.md's "CG's products from the single values": the unit test's printed figures.
SINGLE_CG = "docs/data/single-values-cg-2026-12-25/host_unit_single.txt"


def single_cg(tank, what):
    text = open(os.path.join(ROOT, SINGLE_CG)).read()
    head = re.escape(tank)
    pats = {"res_s": head + r", single values: residual of A_s ([\d.e+-]+)",
            "res_a": head + r", single values: .*?of A ([\d.e+-]+)",
            "bound": head + r", single values: .*?rounding bound ([\d.e+-]+)",
            "it_s": head + r": CG iterations, finest level single (\d+)",
            "it_d": head + r": CG iterations, finest level single \d+, double (\d+)",
            "apart": head + r": CG iterations.*?apart by ([\d.e+-]+)"}
    return float(re.search(pats[what], text).group(1))


for label, tank in (("2D, l0 = 10 mm", "2D tank, l0 = 0.01"), ("2D, l0 = 5 mm", "2D tank, l0 = 0.005"),
                    ("2D, l0 = 2.5 mm", "2D tank, l0 = 0.0025"), ("3D, l0 = 10 mm", "3D tank")):
    pat = (r"\| " + re.escape(label) + r" \| (\d+) / (\d+) \| ([\d.]+)e-10 \| ([\d.]+)e-0(\d) \| "
           r"([\d.]+)e-0(\d) \| ([\d.]+)e-0(\d) \|")
    CLAIMS += [
        ("perf/README.md", (pat, 1), lambda t=tank: single_cg(t, "it_s")),
        ("perf/README.md", (pat, 2), lambda t=tank: single_cg(t, "it_d")),
        ("perf/README.md", (pat, 3), lambda t=tank: single_cg(t, "res_s") * 1e10),
    ]
    for g, what in ((4, "res_a"), (6, "bound"), (8, "apart")):
        # the mantissa at the exponent the table prints (the exponent group follows it)
        def derive(t=tank, w=what, g=g, pat=pat):
            m = re.search(pat, open(os.path.join(ROOT, "perf/README.md"), encoding="utf-8").read())
            return single_cg(t, w) * 10 ** int(m.group(g + 1))
        CLAIMS.append(("perf/README.md", (pat, g), derive))


def kernel_ms_file(rel, label, what="ms"):
    for l in open(os.path.join(ROOT, rel)):
        if l.split()[:2] == ["kernel", label]:
            m = re.search(r"([\d.]+) ms per step,\s+([\d.]+) calls", l)
            return float(m.group(1) if what == "ms" else m.group(2))


K1MM = "docs/data/crater-settled-h100-2026-12-24/h100_call5_kernels_tank1mm.txt"
CLAIMS += [
    ("perf/README.md", r"Kokkos Kernels' products took ([\d.]+) ms a step, most of them CG's",
     lambda: kernel_ms_file(K1MM, "KokkosSparse::spmv<NoTranspose,Dynamic>")),
    ("perf/README.md", r"beside ([\d.]+) ms of the cycle's single-precision residuals",
     lambda: kernel_ms_file(K1MM, "mpsk::Amg::fineResidual")),
    ("perf/README.md", r"single-precision residuals\n\(([\d.]+) a step\)",
     lambda: kernel_ms_file(K1MM, "mpsk::Amg::fineResidual", "calls")),
]


def main():
    failures, checked = [], 0
    texts = {}
    for doc, pattern, derive in CLAIMS:
        if doc not in texts:
            with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
                texts[doc] = f.read()
        pattern, group = pattern if isinstance(pattern, tuple) else (pattern, 1)
        m = re.search(pattern, texts[doc])
        if not m:
            failures.append(f"{doc}: the passage /{pattern}/ is gone: update docs/check_figures.py")
            continue
        quoted = m.group(group)
        decimals = len(quoted.split(".")[1]) if "." in quoted else 0
        value = derive()
        checked += 1
        sign = "+" if quoted[:1] in "+−-" else ""  # a signed figure must keep its sign
        if f"{value:{sign}.{decimals}f}" != quoted_as_python(quoted):
            failures.append(f"{doc}: quotes {quoted} where its data give {value:.{decimals + 2}f}"
                            f" (/{pattern}/)")
    print(f"check_figures: {checked} quoted figures checked against their data, "
          f"{len(failures)} disagree")
    for f in failures:
        print("  " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
