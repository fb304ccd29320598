#!/usr/bin/env python3
"""Count the folds of a deformed 2D outline (surface-*.vtu written by sulcus).

Walks the polyline in order and counts the sulci: local minima of the
distance to the centre that lie deeper than DEPTH below both neighbouring
maxima (default 0.02, i.e. about one cortical thickness), so that wiggles
of a single cell are not counted.

    count_folds.py surface-final.vtu [DEPTH]
"""
import math
import os
import re
import sys


def read_polyline(path):
    """The points of a surface-*.vtu polyline in the order of its segments:
    a closed outline from its first segment, an open one (the top of a
    layer) from its end with the smaller x. Folds turn the outline over,
    so no coordinate orders it."""
    text = open(path).read()
    arrays = re.findall(r"<DataArray[^>]*>(.*?)</DataArray>", text, re.S)
    xyz = [float(v) for v in arrays[0].split()]
    points = [(xyz[i], xyz[i + 1]) for i in range(0, len(xyz), 3)]
    conn = [int(v) for v in arrays[1].split()]
    nxt = {conn[i]: conn[i + 1] for i in range(0, len(conn), 2)}
    prev = {b: a for a, b in nxt.items()}
    ends = [a for a in nxt if a not in prev]
    start = min(ends, key=lambda i: points[i][0]) if ends else conn[0]
    order = [start]
    while (order[-1] in nxt and nxt[order[-1]] != start
           and len(order) <= len(points)):
        order.append(nxt[order[-1]])
    return [points[i] for i in order]


def count_sulci(radii, depth):
    n = len(radii)
    # Start the walk at the global maximum so that the cyclic sequence is
    # cut at a crown.
    k = max(range(n), key=lambda i: radii[i])
    r = radii[k:] + radii[:k] + [radii[k]]
    count, peak, valley, descending = 0, r[0], r[0], True
    for v in r[1:]:
        if descending:
            valley = min(valley, v)
            if v > valley + depth and peak > valley + depth:
                count += 1
                descending, peak = False, v
        else:
            peak = max(peak, v)
            if v < peak - depth:
                descending, valley = True, v
    return count


def outline_sulci(path, depth=0.02):
    """The sulci of the outline in surface file PATH ("" if there is none),
    counted on the distance to the centre."""
    if not os.path.exists(path):
        return ""
    return count_sulci([math.hypot(x, y) for x, y in read_polyline(path)],
                       depth)


if __name__ == "__main__":
    print(outline_sulci(sys.argv[1],
                        float(sys.argv[2]) if len(sys.argv) > 2 else 0.02))
