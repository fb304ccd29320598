#!/bin/sh
# 3D part of the adaptivity study: the ellipsoid of
# parameter_files/ellipsoid_3d.prm (semi-axes 1, 0.8, 0.6, h = 0.1 - 0.05 t,
# stiffness ratio 1, K = 5 mu, rate schedule alpha = 1.9) on the smooth part
# of the path (to t = END, default 0.2, before the snap near t = 0.25),
# 2 MPI ranks, CG + ML AMG: graded meshes (global + cortex refinements) and
# adaptive meshes (layer + sulcus criteria with N cells across h(t), up to
# level 7).
# Error measure: the elastic energy at t = END against the finest run
# (REFERENCE), which is where the growing layer's resolution shows; the
# folded state at t = 1 is out of reach on 2 cores (doc/adaptivity.md).
# Writes results_3d.csv here.
#
#   benchmarks/adaptivity/run_3d.sh [BUILD_DIR] [END]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
end=${2:-0.2}
work=${WORK:-$here/runs_3d}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work"

# name global cortex adaptive cells_across (N); G4C0, G5C0 are uniform
cases="G4C0 4 0 0 0
G5C0 5 0 0 0
G1C2 1 2 0 0
G2C2 2 2 0 0
G2C3 2 3 0 0
N1.5 1 0 1 1.5
N3 1 0 1 3
N6 1 0 1 6"
reference=${REFERENCE:-N6}

echo "$cases" | while read -r name global cortex adaptive across; do
  dir="$work/$name"
  # KEEP=1 reruns only the cases without results.
  [ "${KEEP:-0}" = 1 ] && [ -f "$dir/out/statistics.csv" ] && continue
  rm -rf "$dir" && mkdir -p "$dir"
  sed -e "s/set Global refinements *= *[0-9]*/set Global refinements = $global/" \
      -e "s/set Cortex refinements *= *[0-9]*/set Cortex refinements = $cortex/" \
      -e "/^subsection Output/,\$d" "$top/parameter_files/ellipsoid_3d.prm" > "$dir/case.prm"
  cat >> "$dir/case.prm" <<PRM
subsection Output
  set Interval = 0
  set Write solution = false
end
subsection Time integration
  set End time = $end
end
PRM
  [ "$adaptive" = 1 ] && cat >> "$dir/case.prm" <<PRM
subsection Adaptive refinement
  set Enable = true
  set Criteria = layer, sulcus
  set Interval = 5
  set Maximum level = 7
  set Cells across thickness = $across
end
PRM
  start=$(date +%s.%N)
  mpirun -np 2 --oversubscribe "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" < /dev/null > "$dir/log" 2>&1 ||
    { echo "$name failed:"; tail -n 3 "$dir/log"; }
  stop=$(date +%s.%N)
  awk -v a="$start" -v b="$stop" 'BEGIN {print b - a}' > "$dir/wall"
  echo "$name done in $(cat "$dir/wall") s"
done

re=$(awk -F, 'NR > 1 { e = $10 } END { print e }' "$work/$reference/out/statistics.csv")
echo "case,adaptive,t,cells,dofs,min_cells_across_h,wall_s,energy,energy_error" > "$here/results_3d.csv"
echo "$cases" | while read -r name global cortex adaptive n; do
  dir="$work/$name"
  across=$(sed -n 's/.*at least \([0-9.]*\) cells across.*/\1/p' "$dir/log" | tail -n 1)
  if [ "$adaptive" = 1 ]; then
    across=$(awk -F, 'NR > 1 { a = $10 } END { print a }' "$dir/out/adaptation.csv")
  fi
  awk -F, -v n="$name" -v a="$adaptive" -v w="$(cat "$dir/wall")" -v re="$re" -v x="$across" '
    NR > 1 { t = $3; c = $5; d = $6; e = $10 }
    END { err = (e - re) / re; if (err < 0) err = -err
          printf "%s,%s,%s,%d,%d,%s,%.1f,%.8g,%.3g\n", n, a, t, c, d, x, w, e, err }' \
    "$dir/out/statistics.csv" >> "$here/results_3d.csv"
done
cat "$here/results_3d.csv"
