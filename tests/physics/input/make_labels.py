#!/usr/bin/env python3
"""Write the inputs of the growth-mask tests: the icosphere
tests/mesh/input/sphere.off scaled by 10 and moved by (5, 0, 3)
(sphere_moved.off, so that the labels are found only through the
import's normalisation), its per-vertex labels as ASCII GIfTI, 1 at the
vertices above the centre (the northern half grows) and 0 elsewhere
(sphere_north.shape.gii), and a file with two fields and a file with too
few values for the bad-input cases."""
import os

here = os.path.dirname(os.path.abspath(__file__))
off = os.path.join(here, "..", "..", "mesh", "input", "sphere.off")
lines = [l for l in open(off) if l.strip() and not l.startswith("#")]
n = int(lines[1].split()[0])
z = [float(l.split()[2]) for l in lines[2:2 + n]]


def array(name, values):
    data = "\n".join("%g" % v for v in values)
    return ('<DataArray Intent="NIFTI_INTENT_LABEL" DataType="NIFTI_TYPE_FLOAT32" '
            'ArrayIndexingOrder="RowMajorOrder" Dimensionality="1" Dim0="%d" '
            'Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" '
            'ExternalFileOffset="0">\n<MetaData><MD><Name>Name</Name><Value>%s'
            '</Value></MD></MetaData>\n<Data>\n%s\n</Data>\n</DataArray>\n'
            % (len(values), name, data))


def write(name, arrays):
    with open(os.path.join(here, name), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<GIFTI Version="1.0" '
                'NumberOfDataArrays="%d">\n' % len(arrays))
        for a in arrays:
            f.write(a)
        f.write("</GIFTI>\n")


with open(os.path.join(here, "sphere_moved.off"), "w") as f:
    f.write("OFF\n# tests/mesh/input/sphere.off times 10, moved by (5, 0, 3)\n")
    f.write(lines[1])
    for l in lines[2:2 + n]:
        x, y, zz = (float(c) for c in l.split()[:3])
        f.write("%.9g %.9g %.9g\n" % (10 * x + 5, 10 * y, 10 * zz + 3))
    f.writelines(lines[2 + n:])
north = [1. if zi > 0 else 0. for zi in z]
write("sphere_north.shape.gii", [array("grows", north)])
write("sphere_two_fields.shape.gii",
      [array("grows", north), array("other", [1.] * n)])
write("sphere_short.shape.gii", [array("grows", north[:-2])])
