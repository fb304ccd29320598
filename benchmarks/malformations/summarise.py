#!/usr/bin/env python3
"""Summarise benchmarks/malformations runs (one directory per cortex
thickness): at every output time, GI and the folds of the deformed outline,
counted three ways so that no single threshold decides the comparison:

- sulci_0.02: minima of the distance to the centre 0.02 below both
  neighbouring crowns (benchmarks/disk_2d/count_folds.py, the threshold
  of doc/verification.md, 0.4 of the normal h(0));
- sulci_0.4h: the same with the depth 0.4 h(0) of the run's own cortex;
- mode: the strongest Fourier mode (>= 2) of that distance along the
  outline's arc length, threshold free.

spacing is the initial circumference 2 pi over sulci_0.4h, and
spacing_over_h that spacing in units of h(t).

    summarise.py RUNS_DIR > results.csv
"""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "disk_2d"))
from count_folds import count_sulci, read_polyline  # noqa: E402


def dominant_mode(points, samples=2048, highest=256):
    """The strongest Fourier mode (2 to HIGHEST) of the distance to the
    centre, sampled uniformly in the arc length of the closed outline."""
    closed = points + points[:1]
    s = [0.0]
    for (x0, y0), (x1, y1) in zip(closed, closed[1:]):
        s.append(s[-1] + math.hypot(x1 - x0, y1 - y0))
    r = [math.hypot(x, y) for x, y in closed]
    uniform, j = [], 0
    for i in range(samples):
        target = s[-1] * i / samples
        while s[j + 1] < target:
            j += 1
        w = (target - s[j]) / (s[j + 1] - s[j]) if s[j + 1] > s[j] else 0
        uniform.append((1 - w) * r[j] + w * r[j + 1])
    mean = sum(uniform) / samples
    uniform = [u - mean for u in uniform]
    angle = [2 * math.pi * i / samples for i in range(samples)]

    def power(k):
        c = sum(u * math.cos(k * a) for u, a in zip(uniform, angle))
        d = sum(u * math.sin(k * a) for u, a in zip(uniform, angle))
        return c * c + d * d

    return max(range(2, highest + 1), key=power)


def rows_of(directory):
    with open(os.path.join(directory, "run.txt")) as f:
        status, wall = f.read().split()
    # h(t) = h0 - slope t, as run.sh wrote it into the case's parameters.
    with open(os.path.join(directory, "case.prm")) as f:
        h0, slope = (float(v) for v in re.search(
            r"set Thickness = ([0-9.]+) - ([0-9.]+)\*t", f.read()).groups())
    out = os.path.join(directory, "out")
    with open(os.path.join(out, "statistics.csv")) as f:
        stats = list(csv.DictReader(f))
    name = os.path.basename(directory)
    k = 1
    while os.path.exists(os.path.join(out, "surface-%05d.vtu" % k)):
        t = 0.1 * k
        row = [r for r in stats if float(r["t"]) <= t + 1e-9][-1]
        points = read_polyline(os.path.join(out, "surface-%05d.vtu" % k))
        radii = [math.hypot(x, y) for x, y in points]
        h = h0 - slope * t
        own = count_sulci(radii, 0.4 * h0)
        yield {
            "case": name,
            "h0": h0,
            "t": "%.1f" % t,
            "h_t": "%.4f" % h,
            "gi": "%.4f" % float(row["gyrification_index"]),
            "sulci_0.02": count_sulci(radii, 0.02),
            "sulci_0.4h": own,
            "mode": dominant_mode(points),
            "spacing": "%.4f" % (2 * math.pi / own) if own else "",
            "spacing_over_h": "%.2f" % (2 * math.pi / own / h) if own else "",
            "contact_pairs": row["contact_pairs"],
            "self_intersections": row["self_intersections"],
            "exit": status,
            "wall_s": wall,
        }
        k += 1


if __name__ == "__main__":
    runs = sys.argv[1]
    rows = [row for d in sorted(os.listdir(runs))
            if os.path.exists(os.path.join(runs, d, "run.txt"))
            for row in rows_of(os.path.join(runs, d))]
    writer = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]),
                            lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
