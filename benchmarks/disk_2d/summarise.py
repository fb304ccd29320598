#!/usr/bin/env python3
"""Summarise benchmarks/disk_2d runs (one directory per mesh): DoFs, exit
code, wall time, steps, Newton iterations, onset (first t with GI > 1.01),
first self-contact of the outer surface, GI at t = 0.4 and at the end, and
the number of sulci at t = 0.4 and at the end (count_folds.py on the
surface files; depth 0.02, about one cortical thickness).

    summarise.py RUNS_DIR > results.csv
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from count_folds import outline_sulci  # noqa: E402


def first_t(rows, test):
    hits = [float(r["t"]) for r in rows if test(r)]
    return hits[0] if hits else ""


def summary(directory):
    with open(os.path.join(directory, "run.txt")) as f:
        status, wall = f.read().split()
    out = os.path.join(directory, "out")
    with open(os.path.join(out, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    gi = lambda r: float(r["gyrification_index"])
    at_04 = [r for r in rows if float(r["t"]) <= 0.4 + 1e-9][-1]
    last = rows[-1]
    return {
        "mesh": os.path.basename(directory),
        "dofs": last["n_dofs"],
        "exit": status,
        "wall_s": "%.0f" % float(wall),
        "steps": len(rows) - 1,
        "newton": sum(int(r["newton_iterations"]) for r in rows),
        "onset_t": first_t(rows, lambda r: gi(r) > 1.01),
        "first_contact_t": first_t(rows, lambda r: int(r["self_intersections"]) > 0),
        "gi_0.4": "%.4f" % gi(at_04),
        "sulci_0.4": outline_sulci(os.path.join(out, "surface-00004.vtu")),
        "t_end": last["t"],
        "gi_end": "%.4f" % gi(last),
        "sulci_end": outline_sulci(os.path.join(out, "surface-final.vtu")),
    }


if __name__ == "__main__":
    runs = sys.argv[1]
    rows = [summary(os.path.join(runs, d)) for d in sorted(os.listdir(runs))
            if os.path.exists(os.path.join(runs, d, "run.txt"))]
    writer = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
