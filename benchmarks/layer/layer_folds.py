#!/usr/bin/env python3
"""Crease count and spacing of the top surface of a deformed layer.

Reads a surface-*.vtu polyline written by sulcus for the layer scene,
follows it along its segments and counts the creases: excursions of the
surface deeper than DEPTH (default h / 2, h = 0.05) below its median
height. Prints the count, the mean spacing W / count in units of h and
the depth of the deepest crease in units of h.

    layer_folds.py surface.vtu WIDTH [H] [DEPTH]
"""
import re
import sys


def read_points(path):
    """The points of the polyline in the order of its segments (a crease
    folds the surface over, so x alone does not order it)."""
    text = open(path).read()
    arrays = re.findall(r"<DataArray[^>]*>(.*?)</DataArray>", text, re.S)
    xyz = [float(v) for v in arrays[0].split()]
    points = [(xyz[i], xyz[i + 1]) for i in range(0, len(xyz), 3)]
    conn = [int(v) for v in arrays[1].split()]
    nxt = {conn[i]: conn[i + 1] for i in range(0, len(conn), 2)}
    prev = {b: a for a, b in nxt.items()}
    ends = [a for a in nxt if a not in prev]
    # Start at the end with the smaller reference x (either works).
    start = min(ends, key=lambda i: points[i][0]) if ends else conn[0]
    order = [start]
    while order[-1] in nxt and len(order) <= len(points):
        order.append(nxt[order[-1]])
    return [points[i] for i in order]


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
    pts = read_points(path)
    # Periodic sides: start the walk at the highest point, so that a crease
    # at the seam is counted once.
    y = [p[1] for p in pts]
    k = max(range(len(y)), key=lambda i: y[i])
    s = creases(y[k:] + y[:k], depth)
    spacing = width / len(s) / h if s else float("inf")
    print(f"{len(s)} {spacing:.2f} {max(s) / h if s else 0.:.3f}")
