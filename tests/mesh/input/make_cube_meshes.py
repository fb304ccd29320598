#!/usr/bin/env python3
"""Writes one multi-element tetrahedral mesh in every volume format that
sulcus reads (tests/mesh/import_cube162_*.prm): the cube [-1, 1]^3 cut into
3 x 3 x 3 sub-cubes of six tetrahedra each (162 tetrahedra, 64 vertices),
its inner vertices moved at random and its face vertices moved within their
faces, so the volume stays 8 and no two tetrahedra are alike. Every file
holds the same mesh with the elements a mesher writes beside the
tetrahedra (boundary triangles, edges, points, cell data), which the readers
must skip, so every import must report the same. Run it in this folder;
the files are committed, so it only needs to run when the mesh changes.
"""
import itertools
import random
import struct

N = 3
random.seed(7)


def grid_index(i, j, k):
    return (i * (N + 1) + j) * (N + 1) + k


def make_vertices():
    h = 2.0 / N
    vertices = []
    for i, j, k in itertools.product(range(N + 1), repeat=3):
        p = [-1.0 + h * i, -1.0 + h * j, -1.0 + h * k]
        for axis, index in enumerate((i, j, k)):
            # a coordinate on the cube's boundary stays there
            if 0 < index < N:
                p[axis] += random.uniform(-0.08, 0.08) * h
        vertices.append(p)
    return vertices


def signed_volume_6(v, t):
    a, b, c, d = (v[x] for x in t)
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    z = [d[i] - a[i] for i in range(3)]
    return (u[0] * (w[1] * z[2] - w[2] * z[1])
            - u[1] * (w[0] * z[2] - w[2] * z[0])
            + u[2] * (w[0] * z[1] - w[1] * z[0]))


def make_tetrahedra(vertices):
    tets = []
    for i, j, k in itertools.product(range(N), repeat=3):
        for order in itertools.permutations(range(3)):
            corner = [0, 0, 0]
            path = [grid_index(i, j, k)]
            for axis in order:
                corner[axis] += 1
                path.append(grid_index(i + corner[0], j + corner[1],
                                       k + corner[2]))
            if signed_volume_6(vertices, path) < 0:
                path[2], path[3] = path[3], path[2]
            assert signed_volume_6(vertices, path) > 1e-3
            tets.append(path)
    return tets


def boundary_triangles(tets):
    count = {}
    for t in tets:
        for face in ((t[1], t[2], t[3]), (t[0], t[3], t[2]),
                     (t[0], t[1], t[3]), (t[0], t[2], t[1])):
            key = tuple(sorted(face))
            count.setdefault(key, []).append(face)
    return [faces[0] for faces in count.values() if len(faces) == 1]


def write_msh2_ascii(name, v, tets, tris):
    with open(name, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        f.write("$PhysicalNames\n2\n2 1 \"surface\"\n3 2 \"brain\"\n"
                "$EndPhysicalNames\n")
        f.write("$Nodes\n%d\n" % len(v))
        for n, p in enumerate(v):
            f.write("%d %.17g %.17g %.17g\n" % (n + 1, *p))
        f.write("$EndNodes\n$Elements\n%d\n" % (1 + len(tris) + len(tets)))
        f.write("1 15 2 0 1 1\n")
        e = 2
        for t in tris:
            f.write("%d 2 2 1 1 %d %d %d\n" % (e, *(x + 1 for x in t)))
            e += 1
        for t in tets:
            f.write("%d 4 2 2 1 %d %d %d %d\n" % (e, *(x + 1 for x in t)))
            e += 1
        f.write("$EndElements\n")


def write_msh2_binary(name, v, tets, tris):
    with open(name, "wb") as f:
        f.write(b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1)
                + b"\n$EndMeshFormat\n")
        f.write(b"$Nodes\n%d\n" % len(v))
        for n, p in enumerate(v):
            f.write(struct.pack("<i3d", n + 1, *p))
        f.write(b"\n$EndNodes\n$Elements\n%d\n" % (len(tris) + len(tets)))
        f.write(struct.pack("<3i", 2, len(tris), 2))
        for e, t in enumerate(tris):
            f.write(struct.pack("<6i", e + 1, 1, 1, *(x + 1 for x in t)))
        f.write(struct.pack("<3i", 4, len(tets), 2))
        for e, t in enumerate(tets):
            f.write(struct.pack("<7i", len(tris) + e + 1, 2, 1,
                                *(x + 1 for x in t)))
        f.write(b"\n$EndElements\n")


def write_msh4_ascii(name, v, tets, tris):
    with open(name, "w") as f:
        f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
        f.write("$Entities\n0 0 1 1\n"
                "1 -1 -1 -1 1 1 1 1 1 0\n"
                "1 -1 -1 -1 1 1 1 1 2 1 1\n$EndEntities\n")
        f.write("$Nodes\n1 %d 1 %d\n3 1 0 %d\n" % (len(v), len(v), len(v)))
        for n in range(len(v)):
            f.write("%d\n" % (n + 1))
        for p in v:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        f.write("$EndNodes\n")
        total = len(tris) + len(tets)
        f.write("$Elements\n2 %d 1 %d\n" % (total, total))
        f.write("2 1 2 %d\n" % len(tris))
        for e, t in enumerate(tris):
            f.write("%d %d %d %d\n" % (e + 1, *(x + 1 for x in t)))
        f.write("3 1 4 %d\n" % len(tets))
        for e, t in enumerate(tets):
            f.write("%d %d %d %d %d\n" % (len(tris) + e + 1,
                                          *(x + 1 for x in t)))
        f.write("$EndElements\n")


def write_medit(name, v, tets, tris):
    with open(name, "w") as f:
        f.write("MeshVersionFormatted 2\n\nDimension 3\n\n")
        f.write("Vertices\n%d\n" % len(v))
        for p in v:
            f.write("%.17g %.17g %.17g 0\n" % tuple(p))
        f.write("\nEdges\n1\n1 2 1\n")
        f.write("\nTriangles\n%d\n" % len(tris))
        for t in tris:
            f.write("%d %d %d 1\n" % tuple(x + 1 for x in t))
        f.write("\nTetrahedra\n%d\n" % len(tets))
        for t in tets:
            f.write("%d %d %d %d 2\n" % tuple(x + 1 for x in t))
        f.write("\nEnd\n")


def write_netgen(name, v, tets, tris):
    with open(name, "w") as f:
        f.write("%d\n" % len(v))
        for p in v:
            f.write("  %.17g %.17g %.17g\n" % tuple(p))
        f.write("%d\n" % len(tets))
        for t in tets:
            # Netgen's volume elements are negatively oriented
            f.write("1 %d %d %d %d\n" % (t[0] + 1, t[2] + 1, t[1] + 1, t[3] + 1))
        f.write("%d\n" % len(tris))
        for t in tris:
            f.write("1 %d %d %d\n" % tuple(x + 1 for x in t))


def write_vtk(name, v, tets, tris):
    with open(name, "w") as f:
        f.write("# vtk DataFile Version 3.0\ncube of 162 tetrahedra\nASCII\n"
                "DATASET UNSTRUCTURED_GRID\n")
        f.write("POINTS %d double\n" % len(v))
        for p in v:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        cells = len(tris) + len(tets)
        f.write("CELLS %d %d\n" % (cells, 4 * len(tris) + 5 * len(tets)))
        for t in tris:
            f.write("3 %d %d %d\n" % tuple(t))
        for t in tets:
            f.write("4 %d %d %d %d\n" % tuple(t))
        f.write("CELL_TYPES %d\n" % cells)
        f.write("5\n" * len(tris) + "10\n" * len(tets))
        f.write("CELL_DATA %d\nSCALARS material int 1\nLOOKUP_TABLE default\n"
                % cells)
        f.write("1\n" * len(tris) + "2\n" * len(tets))


def write_vtu(name, v, tets, tris):
    cells = tris + tets
    offsets = list(itertools.accumulate(len(c) for c in cells))
    types = [5] * len(tris) + [10] * len(tets)
    with open(name, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" '
                'version="0.1" byte_order="LittleEndian">\n'
                '  <UnstructuredGrid>\n'
                '    <Piece NumberOfPoints="%d" NumberOfCells="%d">\n'
                % (len(v), len(cells)))
        f.write('      <PointData Scalars="x">\n'
                '        <DataArray type="Float64" Name="x" format="ascii">\n')
        f.write(" ".join("%.17g" % p[0] for p in v) + "\n")
        f.write('        </DataArray>\n      </PointData>\n')
        f.write('      <Points>\n        <DataArray type="Float64" '
                'NumberOfComponents="3" format="ascii">\n')
        for p in v:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        f.write('        </DataArray>\n      </Points>\n      <Cells>\n')
        f.write('        <DataArray type="Int32" Name="connectivity" '
                'format="ascii">\n')
        for c in cells:
            f.write(" ".join(str(x) for x in c) + "\n")
        f.write('        </DataArray>\n        <DataArray type="Int32" '
                'Name="offsets" format="ascii">\n')
        f.write(" ".join(str(x) for x in offsets) + "\n")
        f.write('        </DataArray>\n        <DataArray type="UInt8" '
                'Name="types" format="ascii">\n')
        f.write(" ".join(str(x) for x in types) + "\n")
        f.write('        </DataArray>\n      </Cells>\n    </Piece>\n'
                '  </UnstructuredGrid>\n</VTKFile>\n')


vertices = make_vertices()
tetrahedra = make_tetrahedra(vertices)
triangles = boundary_triangles(tetrahedra)
assert len(tetrahedra) == 6 * N ** 3 and len(triangles) == 12 * N * N
write_msh2_ascii("cube162.msh", vertices, tetrahedra, triangles)
write_msh2_binary("cube162_bin2.msh", vertices, tetrahedra, triangles)
write_msh4_ascii("cube162_4.msh", vertices, tetrahedra, triangles)
write_medit("cube162_medit.mesh", vertices, tetrahedra, triangles)
write_netgen("cube162_netgen.mesh", vertices, tetrahedra, triangles)
write_vtk("cube162.vtk", vertices, tetrahedra, triangles)
write_vtu("cube162.vtu", vertices, tetrahedra, triangles)
