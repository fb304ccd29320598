"""Rewrites an ASCII PLY triangle surface (as sulcus-morph sample writes it:
x y z per vertex, then '3 a b c' per face) as binary little-endian PLY.

    to_binary_ply.py IN.ply OUT.ply
"""
import sys

import numpy as np

source, target = sys.argv[1], sys.argv[2]
with open(source) as f:
    if f.readline().strip() != "ply":
        sys.exit(source + ": not a PLY file")
    n_vertices = n_faces = 0
    while True:
        words = f.readline().split()
        if words[:2] == ["element", "vertex"]:
            n_vertices = int(words[2])
        elif words[:2] == ["element", "face"]:
            n_faces = int(words[2])
        elif words[:1] == ["end_header"]:
            break
    vertices = np.loadtxt(f, max_rows=n_vertices)[:, :3]
    faces = np.loadtxt(f, max_rows=n_faces, dtype=np.int32)[:, 1:4]
with open(target, "wb") as out:
    out.write(b"ply\nformat binary_little_endian 1.0\n"
              b"element vertex %d\nproperty double x\nproperty double y\n"
              b"property double z\nelement face %d\n"
              b"property list uchar int vertex_indices\nend_header\n"
              % (n_vertices, n_faces))
    out.write(vertices.astype("<f8").tobytes())
    records = np.zeros(n_faces, dtype=[("n", "u1"), ("i", "<i4", 3)])
    records["n"] = 3
    records["i"] = faces
    out.write(records.tobytes())
