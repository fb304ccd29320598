#!/usr/bin/env python3
"""results.csv of the layer study from its runs (see run.sh).

Per run: cells, t where GI - 1 first exceeds 1e-4 (the flat state is
lost) and the film strain 1 - 1/sqrt(1 + 2t) there, the t where GI - 1
exceeds 1e-2 (the snap), the last t reached,
the creases of the top surface at the first output at least 0.04 past the
onset and at the last output (count, spacing / h, depth of the deepest /
h), and the wall time.

    summarise.py RUNS_DIR > results.csv
"""
import csv
import glob
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))


def folds(surface, width):
    out = subprocess.run([sys.executable, os.path.join(here, "layer_folds.py"),
                          surface, str(width)], capture_output=True,
                         text=True, check=True).stdout.split()
    return out


print("name,cortex_refinements,period_h,cells,onset_t,onset_strain,snap_t,last_t,"
      "t_past,creases_past,spacing_past_h,depth_past_h,"
      "creases_end,spacing_end_h,depth_end_h,wall_s")
for d in sorted(glob.glob(os.path.join(sys.argv[1], "*"))):
    name = os.path.basename(d)
    rows = list(csv.DictReader(open(os.path.join(d, "out", "statistics.csv"))))
    prm = open(os.path.join(d, "case.prm")).read()
    width = float(prm.split("set Width")[1].split("=")[1].split()[0])
    cortex = prm.split("Cortex refinements")[1].split("=")[1].split()[0]
    onset = next((r for r in rows
                  if float(r["gyrification_index"]) - 1 > 1e-4), None)
    t0 = float(onset["t"]) if onset else float("nan")
    snap = next((float(r["t"]) for r in rows
                 if float(r["gyrification_index"]) - 1 > 1e-2), float("nan"))
    strain = 1 - 1 / math.sqrt(1 + 2 * t0) if onset else float("nan")
    # surface-k.vtu is written with solution-k.pvtu, whose t is in the pvd.
    pvd = open(os.path.join(d, "out", "solution.pvd")).read()
    times = [float(v) for v in re.findall(r'timestep="([^"]*)"', pvd)]
    surfaces = sorted(glob.glob(os.path.join(d, "out", "surface-[0-9]*.vtu")))
    k_past = next((k for k, t in enumerate(times)
                   if onset and t >= t0 + 0.04 - 1e-9), len(surfaces) - 1)
    past, t_past = surfaces[k_past], times[k_past]
    a = folds(past, width)
    b = folds(surfaces[-1], width)
    print(f"{name},{cortex},{width / 0.05:.0f},{rows[-1]['n_active_cells']},"
          f"{t0:.4f},{strain:.4f},{snap:.4f},{float(rows[-1]['t']):.4f},"
          f"{t_past:.2f},"
          f"{a[0]},{a[1]},{a[2]},{b[0]},{b[1]},{b[2]},"
          f"{float(rows[-1]['wall_time_s']):.0f}")
