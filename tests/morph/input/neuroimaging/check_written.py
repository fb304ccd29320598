#!/usr/bin/python3
"""Reads the files sulcus-morph writes with nibabel and compares them with
the fixtures nibabel wrote (make_fixtures.py): the check of the writers
against an independent reader. Run in an empty folder:

    check_written.py SULCUS_MORPH FIXTURES_DIR

Prints one line per file and exits non-zero on any difference.
"""
import subprocess
import sys

import nibabel as nib
import numpy as np

morph, fixtures = sys.argv[1], sys.argv[2].rstrip("/") + "/"
pial = fixtures + "lh.sphere.pial"
data = fixtures + "lh.height," + fixtures + "lh.radius2"
for args in (
    [pial, "--data", data, "--out", "ours.gii"],
    [pial, "--data", data, "--out", "ours.curv"],
    ["ours.gii", "--out", "ours.pial"],
    ["ours.gii", "--data", "ours.gii", "--out", "ours.shape.gii"],
    ["ours.gii", "--out", "ours.surf.gii"],
):
    subprocess.run([morph, "convert"] + args, check=True, stdout=subprocess.DEVNULL)

xyz0, faces0 = nib.freesurfer.read_geometry(pial)
fields0 = {n: nib.freesurfer.read_morph_data(fixtures + "lh." + n) for n in ("height", "radius2")}
failures = 0


def check(what, ok):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


g = nib.load("ours.gii")
check("ours.gii: point set", np.array_equal(g.darrays[0].data, xyz0))
check("ours.gii: triangles", np.array_equal(g.darrays[1].data, faces0))
for a in g.darrays[2:]:
    check("ours.gii: field " + a.meta["Name"], np.array_equal(a.data, fields0[a.meta["Name"]]))
xyz, faces = nib.freesurfer.read_geometry("ours.pial")
check("ours.pial", np.array_equal(xyz, xyz0) and np.array_equal(faces, faces0))
for n in fields0:
    check("ours.%s.curv" % n, np.array_equal(nib.freesurfer.read_morph_data("ours.%s.curv" % n), fields0[n]))
s = nib.load("ours.shape.gii")
check("ours.shape.gii: data only", [a.meta["Name"] for a in s.darrays] == ["height", "radius2"])
s = nib.load("ours.surf.gii")
check("ours.surf.gii: surface only", len(s.darrays) == 2)
sys.exit(1 if failures else 0)
