#!/bin/sh
# Direct solver against CG + ML AMG through the 2D snap, with each Newton
# globalisation: the disk of tests/folding/fold_disk_energy_2d.prm (3850
# DoFs, eta = 1, self-contact on, up to 30 Newton iterations per step) to
# t = 0.4 on one core, RUNS times each. Writes results.csv here: the median
# wall time, the steps, Newton iterations, cut-backs, the largest linear
# iteration count of a step and GI(0.4) of the last run.
#
#   benchmarks/snap_solvers/run.sh [BUILD_DIR] [RUNS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
runs=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "globalisation,linear_solver,runs,wall_s_median,steps,newton_iterations,cutbacks,max_linear_iterations_per_step,gi_end" \
  > "$here/results.csv"
for g in residual energy; do
  for solver in direct cg; do
    sed -e "s/set Globalisation *= *energy/set Globalisation = $g/" \
        -e "s/set Type = direct/set Type = $solver/" \
        "$top/tests/folding/fold_disk_energy_2d.prm" > "$work/case.prm"
    : > "$work/walls"
    r=1
    while [ "$r" -le "$runs" ]; do
      rm -rf "$work/out"
      start=$(date +%s.%N)
      "$build/sulcus" --output-dir "$work/out" "$work/case.prm" > /dev/null
      echo "$(date +%s.%N) $start" | awk '{ printf "%.2f\n", $1 - $2 }' \
        >> "$work/walls"
      r=$((r + 1))
    done
    wall=$(sort -g "$work/walls" | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
    awk -F, -v g="$g" -v s="$solver" -v n="$runs" -v w="$wall" '
      NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      { newton += $(c["newton_iterations"]); cut += $(c["cutbacks"])
        l = $(c["linear_iterations"]); if (l > maxl) maxl = l
        gi = $(c["gyrification_index"]); steps = NR - 2 }
      END { printf "%s,%s,%s,%s,%d,%d,%d,%d,%.4f\n", g, s, n, w, steps,
            newton, cut, maxl, gi }' "$work/out/statistics.csv" \
      >> "$here/results.csv"
  done
done
cat "$here/results.csv"
