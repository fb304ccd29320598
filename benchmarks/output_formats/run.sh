#!/bin/sh
# Bytes and seconds of one output step of the solution in each format, on
# the ellipsoid of case.prm (about a million cells, three output steps per
# run) on NP ranks: VTU with one file per rank (Grouped files = 0), VTU
# written by all ranks into one file (Grouped files = 1, MPI I/O), and
# parallel HDF5 with its XDMF index. The time is the "output" section of
# the timer (cell fields, patches and writing) over its calls; bytes are
# those of the solution files over the output steps. Writes results.csv
# here.
#
#   benchmarks/output_formats/run.sh [BUILD_DIR] [NP]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
np=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "format,grouped_files,np,cells,output_steps,files_per_step,bytes_per_step,seconds_per_step,run_s" > "$here/results.csv"
for variant in "vtu 0" "vtu 1" "hdf5 0"; do
  set -- $variant
  format=$1
  groups=$2
  sed -e "s/set Solution format = vtu/set Solution format = $format/" \
      -e "s/set Grouped files   = 0/set Grouped files   = $groups/" \
      "$here/case.prm" > "$work/case.prm"
  rm -rf "$work/out"
  mpirun -np "$np" "$build/sulcus" --output-dir "$work/out" "$work/case.prm" \
    > "$work/log" 2>&1 ||
    { echo "run failed ($format, $groups):"; tail -n 5 "$work/log"; exit 1; }
  cells=$(sed -n 's/^sulcus: 3D, Q[0-9], \([0-9]*\) cells.*/\1/p' "$work/log" | head -n 1)
  steps=$(ls "$work/out" | grep -c -E '^solution-[0-9]+\.(pvtu|h5)$')
  files=$(ls "$work/out" | grep -c -E '^solution-[0-9]+\.')
  bytes=$(cat "$work"/out/solution* | wc -c)
  awk -F'|' -v f="$format" -v g="$groups" -v np="$np" -v cells="$cells" \
      -v steps="$steps" -v files="$files" -v bytes="$bytes" '
    /^\| output / { calls = $3; t = $4; gsub(/[ s]/, "", t) }
    /Total wallclock/ { w = $3; gsub(/[ s]/, "", w) }
    END { printf "%s,%s,%s,%s,%d,%.0f,%.0f,%.3f,%.1f\n", f, g, np, cells,
          steps, files / steps, bytes / steps, t / calls, w }' \
    "$work/log" >> "$here/results.csv"
  tail -n 1 "$here/results.csv"
done
