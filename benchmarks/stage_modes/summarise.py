#!/usr/bin/env python3
"""Summarise benchmarks/stage_modes runs (one directory per case): exit
code, wall time, accepted steps, Newton iterations, GI and elastic energy
at the split (the end of stage 1, and the first row of stage 2) and at
t = 1, the largest relative penetration, crossing faces at the end, and
the number of sulci of the final outline (benchmarks/disk_2d/
count_folds.py, depth 0.02).

    summarise.py RUNS_DIR SPLIT > results.csv
"""
import csv
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(top, "disk_2d"))
from count_folds import outline_sulci  # noqa: E402


def summary(directory, split):
    with open(os.path.join(directory, "run.txt")) as f:
        status, wall = f.read().split()
    out = os.path.join(directory, "out")
    with open(os.path.join(out, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    staged = any(r["stage"] != "0" for r in rows)
    # Global time of a row: stage 2's clock starts at the split.
    t = lambda r: float(r["t"]) + (split if r["stage"] != "0" else 0.)
    before = [r for r in rows if r["stage"] == "0" and float(r["t"]) <= split + 1e-9][-1]
    after = [r for r in rows if r["stage"] != "0"][0] if staged else before
    last = rows[-1]
    final = os.path.join(out, "stage-2" if staged else "", "surface-final.vtu")
    return {
        "case": os.path.basename(directory),
        "exit": status,
        "wall_s": "%.0f" % float(wall),
        "steps": int(last["step"]),
        "newton": sum(int(r["newton_iterations"]) for r in rows),
        "gi_split": "%.4f" % float(before["gyrification_index"]),
        "energy_split_end": "%.6g" % float(before["elastic_energy"]),
        "energy_stage2_start": "%.6g" % float(after["elastic_energy"]),
        "t_end": "%.4g" % t(last),
        "gi_end": "%.4f" % float(last["gyrification_index"]),
        "energy_end": "%.6g" % float(last["elastic_energy"]),
        "max_rel_penetration": "%.4f" % max(float(r["max_relative_penetration"] or 0) for r in rows),
        "crossing_end": last["self_intersections"],
        "sulci_end": outline_sulci(final),
    }


runs, split = sys.argv[1], float(sys.argv[2])
cases = [os.path.join(runs, d) for d in ("one", "stress", "stressfree")]
rows = [summary(c, split) for c in cases if os.path.exists(os.path.join(c, "run.txt"))]
writer = csv.DictWriter(sys.stdout, fieldnames=list(rows[0].keys()))
writer.writeheader()
writer.writerows(rows)
