#!/usr/bin/python3
"""Writes the FreeSurfer and GIfTI fixtures of the reader tests with nibabel,
an implementation independent of sulcus (Debian: python3-nibabel).

    make_fixtures.py SPHERE.off

SPHERE.off is `sulcus-morph sample sphere --level 1 --out SPHERE.off` (162
vertices on the unit sphere, 320 triangles). Every file holds that sphere or
a per-vertex field of it, "height" = z (so the field has min -1, max 1 and
mean 0 over the symmetric vertex set) and "radius2" = x^2 + y^2 + z^2 = 1.
Run once; the files are committed, so the tests do not need nibabel.
"""
import sys

import numpy as np
import nibabel as nib
from nibabel.gifti import GiftiDataArray, GiftiImage, GiftiMetaData


def read_off(name):
    with open(name) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    xyz = np.array(values[: 3 * nv], dtype=np.float64).reshape(nv, 3)
    faces = np.array(values[3 * nv :], dtype=np.int64).reshape(nf, 4)
    assert (faces[:, 0] == 3).all()
    return xyz.astype(np.float32), faces[:, 1:].astype(np.int32)


def array(data, intent, encoding, name=None, endian="little", order="RowMajorOrder"):
    meta = GiftiMetaData({"Name": name}) if name else None
    a = GiftiDataArray(
        data,
        intent=intent,
        encoding=encoding,
        endian=endian,
        meta=meta,
        ordering=order,
    )
    return a


def save(arrays, name):
    nib.save(GiftiImage(darrays=arrays), name)


xyz, faces = read_off(sys.argv[1])
height = xyz[:, 2].astype(np.float32)
radius2 = (xyz**2).sum(axis=1).astype(np.float32)

# FreeSurfer: a triangle surface with the volume geometry tail that
# FreeSurfer writes, and two curv files.
volume_info = {
    "head": np.array([2, 0, 20], dtype=np.int32),
    "valid": "1  # volume info valid",
    "filename": "orig.mgz",
    "volume": np.array([256, 256, 256]),
    "voxelsize": np.array([1.0, 1.0, 1.0]),
    "xras": np.array([-1.0, 0.0, 0.0]),
    "yras": np.array([0.0, 0.0, -1.0]),
    "zras": np.array([0.0, 1.0, 0.0]),
    "cras": np.array([0.0, 0.0, 0.0]),
}
nib.freesurfer.write_geometry(
    "lh.sphere.pial", xyz, faces, create_stamp="created by nibabel", volume_info=volume_info
)
nib.freesurfer.write_morph_data("lh.height", height)
nib.freesurfer.write_morph_data("lh.radius2", radius2)

# GIfTI in its three inline encodings.
for encoding, stem in [
    ("ASCII", "ascii"),
    ("B64BIN", "base64"),
    ("B64GZ", "gzip"),
]:
    save(
        [
            array(xyz, "NIFTI_INTENT_POINTSET", encoding),
            array(faces, "NIFTI_INTENT_TRIANGLE", encoding),
        ],
        "sphere_%s.surf.gii" % stem,
    )

# Per-vertex data: named and unnamed arrays, big-endian, float64.
save(
    [
        array(height, "NIFTI_INTENT_SHAPE", "B64GZ", name="height"),
        array(radius2.astype(np.float64), "NIFTI_INTENT_NONE", "B64BIN", endian="big"),
    ],
    "sphere.shape.gii",
)

# Surface and data in one file, the point set column-major.
save(
    [
        array(
            np.asfortranarray(xyz), "NIFTI_INTENT_POINTSET", "B64BIN",
            order="ColumnMajorOrder",
        ),
        array(faces, "NIFTI_INTENT_TRIANGLE", "B64GZ"),
        array(height, "NIFTI_INTENT_SHAPE", "ASCII", name="height"),
    ],
    "sphere_colmajor.gii",
)

# Defects, one per file: each reader must name the file and what is wrong.
with open("lh.sphere.pial", "rb") as f:
    surface = f.read()
with open("bad_truncated.pial", "wb") as f:
    f.write(surface[:2000])
nib.freesurfer.write_morph_data("bad_short.height", height[:100])
with open("bad_quad.white", "wb") as f:
    f.write(b"\xff\xff\xff" + surface[3:])
with open("sphere_ascii.surf.gii") as f:
    ascii_surface = f.read()
with open("bad_nan.surf.gii", "w") as f:
    f.write(ascii_surface.replace("0.525731", "nan", 1))
with open("bad_external.surf.gii", "w") as f:
    f.write(ascii_surface.replace('Encoding="ASCII"', 'Encoding="ExternalFileBinary"', 1))
with open("bad_count.surf.gii", "w") as f:
    f.write(ascii_surface.replace('Dim0="320"', 'Dim0="321"', 1))
with open("sphere_gzip.surf.gii") as f:
    gzip_surface = f.read()
start = gzip_surface.index("<Data>") + 6
with open("bad_gzip.surf.gii", "w") as f:
    f.write(gzip_surface[:start] + "AAAA" + gzip_surface[start + 4 :])
