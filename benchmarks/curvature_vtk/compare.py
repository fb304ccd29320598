"""Side-by-side curvature of a million-face torus: VTK's vtkCurvatures (the
filter ParaView's Curvature uses) against sulcus-morph curvature, on one
core, with the errors of both against the exact values.

    compare.py SULCUS_MORPH TORUS.ply WORK_DIR RUNS

TORUS.ply is the jittered torus (radii 1 and 0.4, every vertex on the exact
surface) written as binary PLY. Prints one CSV row per tool: the median
wall times of RUNS runs (reading with the topology; curvature; the whole
run), the RMS error of H relative to the RMS of the exact H, the median of
|H - H_exact| / |H_exact| (the RMS is dominated by a few vertices where
the cotangent formulas fail), and the RMS error of SI.
"""
import statistics
import subprocess
import sys
import time

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

R, r = 1.0, 0.4


def exact(points):
    """Exact H (convex-positive) and K of the torus at its points."""
    rho = np.hypot(points[:, 0], points[:, 1])
    c = np.clip((rho - R) / r, -1, 1)
    K = c / (r * (R + r * c))
    H = (R + 2 * r * c) / (2 * r * (R + r * c))
    return H, K


def shape_index(H, K):
    return 2 / np.pi * np.arctan2(H, np.sqrt(np.maximum(H * H - K, 0)))


def errors(points, H, K):
    """Relative RMS and median errors of H, and the RMS error of SI."""
    He, Ke = exact(points)
    h = np.sqrt(np.mean((H - He) ** 2)) / np.sqrt(np.mean(He ** 2))
    m = np.median(np.abs(H - He) / np.abs(He))
    s = np.sqrt(np.mean((shape_index(H, K) - shape_index(He, Ke)) ** 2))
    return h, m, s


def vtk_run(torus):
    start = time.perf_counter()
    reader = vtk.vtkPLYReader()
    reader.SetFileName(torus)
    reader.Update()
    read = time.perf_counter() - start
    start = time.perf_counter()
    values = {}
    for name, kind in (("H", "SetCurvatureTypeToMean"),
                       ("K", "SetCurvatureTypeToGaussian")):
        f = vtk.vtkCurvatures()
        f.SetInputConnection(reader.GetOutputPort())
        getattr(f, kind)()
        f.Update()
        values[name] = vtk_to_numpy(f.GetOutput().GetPointData().GetScalars())
    curvature = time.perf_counter() - start
    points = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
    return read, curvature, points, values


def main():
    morph, torus, work, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    rows = []
    # VTK, in this process (its module import is not counted).
    reads, curvatures, totals = [], [], []
    for _ in range(runs):
        start = time.perf_counter()
        read, curvature, points, values = vtk_run(torus)
        totals.append(time.perf_counter() - start)
        reads.append(read)
        curvatures.append(curvature)
    H = values["H"].astype(float)
    # vtkCurvatures' sign follows its own normal convention: take the sign
    # that fits the exact values best.
    He, _ = exact(points)
    if np.mean(H * He) < 0:
        H = -H
    h, m, s = errors(points, H, values["K"].astype(float))
    rows.append(("vtkCurvatures", statistics.median(reads),
                 statistics.median(curvatures), statistics.median(totals), h, m, s))

    # sulcus-morph, the whole process: start, read, topology, curvature,
    # statistics and the per-vertex fields, written as CSV (text, which the
    # errors are computed from) and as FreeSurfer curv files (binary, one
    # per field).
    for kind, out in (("CSV", work + "/torus-curvature.csv"),
                      ("curv", work + "/torus.curv")):
        reads, curvatures, totals = [], [], []
        for _ in range(runs):
            start = time.perf_counter()
            text = subprocess.run(
                ["taskset", "-c", "0", morph, "curvature", torus, "--out", out,
                 "--json", "--timings"], check=True, capture_output=True,
                text=True).stdout
            totals.append(time.perf_counter() - start)
            seconds = text[text.index('"seconds":'):]
            value = lambda key: float(
                seconds.split('"' + key + '":')[1].split(",")[0].split("}")[0])
            reads.append(value("read") + value("topology"))
            curvatures.append(value("curvature"))
        if kind == "CSV":
            table = np.loadtxt(out, delimiter=",", skiprows=1)
            h, m, s = errors(table[:, 0:3], table[:, 3], table[:, 4])
        rows.append(("sulcus-morph jet3, " + kind + " out",
                     statistics.median(reads), statistics.median(curvatures),
                     statistics.median(totals), h, m, s))

    print("tool,read_s,curvature_s,total_s,H_relative_rms_error,"
          "H_median_relative_error,SI_rms_error")
    for row in rows:
        print("%s,%.3f,%.3f,%.3f,%.3g,%.3g,%.3g" % row)


if __name__ == "__main__":
    main()
