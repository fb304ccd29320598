#!/usr/bin/env python3
"""Crease count and spacing of the top surface of a deformed layer.

Reads a surface-*.vtu polyline written by sulcus for the layer scene,
follows it along its segments and counts the creases: excursions of the
surface deeper than DEPTH (default h / 2, h = 0.05) below its median
height. Prints the count, the mean spacing W / count in units of h and
the depth of the deepest crease in units of h.

    layer_folds.py surface.vtu WIDTH [H] [DEPTH]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "disk_2d"))
from count_folds import read_polyline  # noqa: E402


def creases(heights, depth):
    """Depths of the excursions of the surface deeper than depth below its
    median height. A crease folds the surface into a loop (self-contact
    is not modelled), whose path has several local minima: counting
    excursions counts each crease once."""
    ref = sorted(heights)[len(heights) // 2]
    found, inside = [], False
    for v in heights:
        if v < ref - depth:
            if not inside:
                found.append(0.)
                inside = True
            found[-1] = max(found[-1], ref - v)
        else:
            inside = False
    return found


if __name__ == "__main__":
    path, width = sys.argv[1], float(sys.argv[2])
    h = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    depth = float(sys.argv[4]) if len(sys.argv) > 4 else 0.5 * h
    pts = read_polyline(path)
    # Periodic sides: start the walk at the highest point, so that a crease
    # at the seam is counted once.
    y = [p[1] for p in pts]
    k = max(range(len(y)), key=lambda i: y[i])
    s = creases(y[k:] + y[:k], depth)
    spacing = width / len(s) / h if s else float("inf")
    print(f"{len(s)} {spacing:.2f} {max(s) / h if s else 0.:.3f}")
