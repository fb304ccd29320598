#!/bin/sh
# Cost of the replicated contact surface as the number of surface faces
# grows: a flat film on a block of n x n x 1 cells (layer.prm), one growth
# step with self-contact on and off, on NP ranks. Reports per size the
# wall time of the contact term ("global terms (contact)" in the timer
# summary), its share of the run, the time per call and per face, and the
# peak resident memory of the largest rank with and without contact: the
# replicated surface, its candidate lists and the couplings they add to
# the matrix. A flat surface is the hard case of the crossing test (every
# pair of faces coplanar). Writes results.csv here.
#
#   benchmarks/contact_cost/run.sh [BUILD_DIR] [NP] [SIZES]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
np=${2:-2}
sizes=${3:-"125 250 500 707"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "n,surface_faces,dofs,np,contact,wall_s,contact_s,contact_calls,contact_share,contact_us_per_face_call,peak_rss_mb" > "$here/results.csv"
for n in $sizes; do
  for contact in true false; do
    sed -e "s/set Width            = 1/set Width            = $n/" \
        -e "s/set Enable = true/set Enable = $contact/" "$here/layer.prm" > "$work/case.prm"
    rm -rf "$work/out"
    rm -f "$work"/rss.*
    mpirun -np "$np" --oversubscribe sh -c '/usr/bin/time -f "rss %M" -o "$0/rss.$OMPI_COMM_WORLD_RANK" "$1" --output-dir "$0/out" "$0/case.prm"' \
      "$work" "$build/sulcus" > "$work/log" 2>&1 ||
      { echo "run failed (n = $n, contact $contact):"; tail -n 5 "$work/log"; exit 1; }
    rss=$(cat "$work"/rss.* | awk '{ if ($2 > m) m = $2 } END { printf "%.0f", m / 1024 }')
    awk -v n="$n" -v np="$np" -v contact="$contact" -v rss="$rss" '
      /surface simplices/ { for (i = 1; i <= NF; ++i) { if ($i == "dofs,") dofs = $(i - 1); if ($i == "surface") faces = $(i - 1) } }
      /Total wallclock/ { split($0, a, "|"); wall = a[3]; sub(/s/, "", wall) }
      /global terms \(contact\)/ { split($0, a, "|"); calls = a[3]; t = a[4]; sub(/s/, "", t) }
      END {
        if (t == "") { t = 0; calls = 0 }
        per = calls > 0 ? 1e6 * t / (calls * faces) : 0
        printf "%d,%d,%d,%d,%s,%.2f,%.2f,%d,%.3f,%.2f,%s\n", n, faces, dofs, np, contact, wall, t, calls, t / wall, per, rss
      }' "$work/log" >> "$here/results.csv"
    tail -n 1 "$here/results.csv"
  done
done
