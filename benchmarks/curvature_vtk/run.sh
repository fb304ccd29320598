#!/bin/sh
# Curvature of a million-face surface, side by side with VTK's
# vtkCurvatures (ParaView's Curvature filter; python3-vtk9 and
# python3-numpy from Debian), on one core (taskset -c 0), median of 3 runs.
#
#   benchmarks/curvature_vtk/run.sh [BUILD_DIR]
#
# The surface is the jittered torus of benchmarks/morph_speed at level 6
# (1,048,576 faces), as binary PLY, which both read. VTK is timed inside
# Python (reading, and its two filter passes for H and K); sulcus-morph as
# the whole process (start, read, topology, jet3 curvature, statistics and
# the per-vertex CSV of 7 fields), with its own read and curvature timings.
# Writes results.csv next to this script.
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
morph="$build/sulcus-morph"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
"$morph" sample torus --mesh jittered --level 6 --out "$work/torus.ply" > /dev/null
/usr/bin/env python3 "$here/to_binary_ply.py" "$work/torus.ply" "$work/torus-binary.ply"
taskset -c 0 /usr/bin/env python3 "$here/compare.py" "$morph" \
  "$work/torus-binary.ply" "$work" 3 | tee "$here/results.csv"
