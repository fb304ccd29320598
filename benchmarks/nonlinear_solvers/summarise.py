#!/usr/bin/env python3
"""Summarise benchmarks/nonlinear_solvers runs: one row per case and solver,
the median wall time over its runs and the totals of the last run's
statistics.csv (steps, Newton and linear iterations, cut-backs, final t,
GI and elastic energy there)."""
import csv
import os
import statistics
import sys


def run_summary(directory):
    with open(os.path.join(directory, "run.txt")) as f:
        status, wall = f.read().split()
    rows = []
    path = os.path.join(directory, "out", "statistics.csv")
    if os.path.exists(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
    total = lambda key: sum(int(r[key]) for r in rows)
    last = rows[-1] if rows else {}
    return {
        "exit": int(status),
        "wall_s": float(wall),
        "steps": len(rows) - 1 if rows else 0,
        "newton": total("newton_iterations") if rows else 0,
        "linear": total("linear_iterations") if rows else 0,
        "cutbacks": total("cutbacks") if rows else 0,
        "t_end": float(last.get("t", "nan")),
        "gi_end": float(last.get("gyrification_index", "nan")),
        "energy_end": float(last.get("elastic_energy", "nan")),
    }


def main(work):
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["case", "solver", "runs", "exit", "wall_s_median",
                  "wall_s_min", "wall_s_max", "steps", "newton_iterations",
                  "linear_iterations", "cutbacks", "t_end", "gi_end",
                  "elastic_energy_end"])
    for case in sorted(os.listdir(work)):
        for solver in sorted(os.listdir(os.path.join(work, case))):
            base = os.path.join(work, case, solver)
            runs = [run_summary(os.path.join(base, r))
                    for r in sorted(os.listdir(base))
                    if os.path.exists(os.path.join(base, r, "run.txt"))]
            if not runs:
                continue
            walls = [r["wall_s"] for r in runs]
            last = runs[-1]
            out.writerow([case, solver, len(runs),
                          max(r["exit"] for r in runs),
                          f"{statistics.median(walls):.2f}",
                          f"{min(walls):.2f}", f"{max(walls):.2f}",
                          last["steps"], last["newton"], last["linear"],
                          last["cutbacks"], f"{last['t_end']:.4f}",
                          f"{last['gi_end']:.4f}",
                          f"{last['energy_end']:.6g}"])


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else
         os.path.join(os.path.dirname(os.path.abspath(__file__)), "runs"))
