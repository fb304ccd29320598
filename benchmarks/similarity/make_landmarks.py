#!/usr/bin/env python3
"""Makes landmark files for two hemispheres from hand-picked waypoints.

  make_landmarks.py SURFACE.off CURVATURE.csv MIRROR_AXIS OUT.txt

The waypoints below were picked by hand on the lateral view of the human
34-week left hemisphere (sulcus-morph curvature --png --view -y): three
sulci, each given by three points in the picture. They are used for both
hemispheres (the right one mirrored along MIRROR_AXIS, "-" for none), so a
curve follows the same sulcus where the brains agree. Each waypoint is
snapped to the visible surface, then to the most sulcal vertex (smallest
shape index) within 0.04 units, and consecutive waypoints are joined by the
shortest edge path on the surface, with edges on gyri (SI > 0) made three
times longer so that the path keeps to the sulcal fundus. Writes one curve
a line, vertex numbers of SURFACE.off.
"""
import heapq
import math
import sys

# (picture x, picture y) in the 900 x 700 view along -y, three per sulcus.
WAYPOINTS = [
    [(405, 390), (400, 480), (395, 580)],
    [(490, 345), (485, 420), (480, 490)],
    [(345, 100), (350, 200), (360, 290)],
]


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    v = [tuple(float(w) for w in words[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
    k = 4 + 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[k])
        faces.append(tuple(int(w) for w in words[k + 1:k + 1 + n]))
        k += 1 + n
    return v, faces


def main():
    surface, csv, mirror, out = sys.argv[1:5]
    v, faces = read_off(surface)
    if mirror != "-":
        a = "xyz".index(mirror)
        v = [tuple(-p[d] if d == a else p[d] for d in range(3)) for p in v]
    rows = [line.split(",") for line in open(csv).read().split("\n")[1:] if line]
    # These surfaces need no repair, so the CSV has one row per vertex.
    assert len(rows) == len(v), "the curvature CSV must list every vertex"
    si = {i: float(row[7]) for i, row in enumerate(rows)}
    lo = [min(p[d] for p in v) for d in range(3)]
    hi = [max(p[d] for p in v) for d in range(3)]
    extent = max(hi[2] - lo[2], hi[0] - lo[0])
    pixel = 1.08 * extent / 700
    cz, cx = 0.5 * (lo[2] + hi[2]), 0.5 * (lo[0] + hi[0])
    neighbours = [set() for _ in v]
    for f in faces:
        for i in range(3):
            neighbours[f[i]].add(f[(i + 1) % 3])
            neighbours[f[(i + 1) % 3]].add(f[i])

    def snap(px, py):
        z, x = cz + (px - 450) * pixel, cx - (py - 350) * pixel
        near = [i for i, p in enumerate(v) if (p[2] - z) ** 2 + (p[0] - x) ** 2 < (10 * pixel) ** 2]
        top = max(near, key=lambda i: v[i][1])
        around = [i for i, p in enumerate(v) if math.dist(p, v[top]) < 0.04 and i in si]
        return min(around, key=lambda i: si[i])

    def path(a, b):
        dist, prev, heap = {a: 0.0}, {}, [(0.0, a)]
        while heap:
            d, i = heapq.heappop(heap)
            if i == b:
                break
            if d > dist[i]:
                continue
            for j in neighbours[i]:
                w = math.dist(v[i], v[j]) * (3.0 if si.get(j, 1) > 0 else 1.0)
                if d + w < dist.get(j, 1e300):
                    dist[j], prev[j] = d + w, i
                    heapq.heappush(heap, (d + w, j))
        p = [b]
        while p[-1] != a:
            p.append(prev[p[-1]])
        return p[::-1]

    with open(out, "w") as f:
        f.write("# landmark curves of %s (made by make_landmarks.py)\n" % surface.split("/")[-1])
        for curve in WAYPOINTS:
            points = [snap(*w) for w in curve]
            vertices = [points[0]]
            for a, b in zip(points, points[1:]):
                vertices += path(a, b)[1:]
            f.write(" ".join(str(i) for i in vertices) + "\n")


main()
