#!/usr/bin/env python3
"""Writes the two surfaces of the registration test (stages_placed_3d.prm):
ellipsoid.off, the ellipsoid with semi-axes (1, 0.8, 0.6) as an icosphere of
1280 triangles mapped onto it, and ellipsoid_moved.off, the same triangles
rotated by 30 degrees about z, scaled by 1.25 and shifted by (0.2, -0.1, 0.05).
Run from this folder: python3 make_ellipsoids.py"""
import math


def icosphere(levels):
    t = (1 + math.sqrt(5)) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9),
         (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2),
         (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                mid[key] = len(v) - 1
            return mid[key]
        g = []
        for a, b, c in f:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return v, f


def write(name, points, faces, comment):
    with open(name, "w") as out:
        out.write("OFF\n# %s\n%d %d 0\n" % (comment, len(points), len(faces)))
        for p in points:
            out.write("%.15g %.15g %.15g\n" % p)
        for a, b, c in faces:
            out.write("3 %d %d %d\n" % (a, b, c))


v, f = icosphere(3)
axes = (1.0, 0.8, 0.6)
e = [tuple(a * x for a, x in zip(axes, p)) for p in v]
write("ellipsoid.off", e, f, "ellipsoid (1, 0.8, 0.6), 1280 triangles")
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
shift = (0.2, -0.1, 0.05)
moved = [(1.25 * (c * x - s * y) + shift[0], 1.25 * (s * x + c * y) + shift[1],
          1.25 * z + shift[2]) for x, y, z in e]
write("ellipsoid_moved.off", moved, f,
      "ellipsoid.off rotated by 30 degrees about z, scaled by 1.25, "
      "shifted by (0.2, -0.1, 0.05)")
