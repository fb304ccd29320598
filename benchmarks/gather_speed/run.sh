#!/bin/sh
# The per-step exchange of the contact surface's coordinates, deal.II's
# serialising all_gather against all_gather_doubles (see gather_speed.cc),
# on 2 ranks for 5,000, 25,000 (the macaque G85 at surface size 0.08),
# 100,000 and 500,000 surface vertices (about 1 M surface faces). Writes
# results.csv; doc/benchmarks.md reads it.
#
#   benchmarks/gather_speed/run.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$(cd "$here/../.." && pwd)/build}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --build "$build" --target sulcus-gather-speed > /dev/null
mpirun -np 2 "$build/sulcus-gather-speed" 5000 25000 100000 500000 > "$here/results.csv"
cat "$here/results.csv"
