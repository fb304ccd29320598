#!/usr/bin/env python3
"""Distance between two deformed 2D outer boundaries (sulcus
surface-*.vtu polylines): prints "mean,max" of the point-to-polyline
distances taken both ways (each vertex of one curve to the other curve),
the sampled Hausdorff distance being the max. Pure Python (no numpy)."""
import math
import re
import sys


def read_polyline(path):
    text = open(path).read()
    points = re.search(r'<Points>.*?format="ascii">(.*?)</DataArray>', text, re.S)
    values = [float(v) for v in points.group(1).split()]
    xy = [(values[i], values[i + 1]) for i in range(0, len(values), 3)]
    conn = re.search(r'Name="connectivity"[^>]*>(.*?)</DataArray>', text, re.S)
    ids = [int(v) for v in conn.group(1).split()]
    return [(xy[ids[i]], xy[ids[i + 1]]) for i in range(0, len(ids) - 1, 2)]


def point_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = dx * dx + dy * dy
    s = 0. if L == 0. else max(0., min(1., ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L))
    return math.hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy)


def one_way(segments_a, segments_b):
    # Bucket the segments of b on a grid for a fast nearest search.
    cell = 0.05
    grid = {}
    for seg in segments_b:
        x0, x1 = sorted((seg[0][0], seg[1][0]))
        y0, y1 = sorted((seg[0][1], seg[1][1]))
        for i in range(int(math.floor(x0 / cell)), int(math.floor(x1 / cell)) + 1):
            for j in range(int(math.floor(y0 / cell)), int(math.floor(y1 / cell)) + 1):
                grid.setdefault((i, j), []).append(seg)
    result = []
    for seg in segments_a:
        p = seg[0]
        i0, j0 = int(math.floor(p[0] / cell)), int(math.floor(p[1] / cell))
        best, ring = float('inf'), 0
        while ring < 100 and best > (ring - 1) * cell:
            for i in range(i0 - ring, i0 + ring + 1):
                for j in range(j0 - ring, j0 + ring + 1):
                    if max(abs(i - i0), abs(j - j0)) != ring:
                        continue
                    for a, b in grid.get((i, j), ()):
                        best = min(best, point_segment(p, a, b))
            ring += 1
        result.append(best)
    return result


a = read_polyline(sys.argv[1])
b = read_polyline(sys.argv[2])
d = one_way(a, b) + one_way(b, a)
print("%.4g,%.4g" % (sum(d) / len(d), max(d)))
