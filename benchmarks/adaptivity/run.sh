#!/bin/sh
# Work-precision study of adaptive refinement (issue: adaptivity): the 2D
# disk with the paper's human parameters (parameter_files/default.prm:
# h = 0.05 - 0.03 t, stiffness ratio 1, K = 5 mu, rate schedule alpha = 1.9)
# grown to t = END (default 1) on static graded meshes (global refinements + cortex
# refinements, the shipped way) and with adaptive refinement (layer +
# sulcus criteria, 3 cells across h(t)), Q1 and Q2. Every run uses the same
# step control. Error measures at t = END against a reference run (the
# finest that finishes; chosen with REFERENCE): GI, elastic energy and the
# distance between the deformed outer boundaries (mean and maximum, both
# directions, surface_distance.py). Writes results.csv and the plots
# error_vs_dofs.png and error_vs_time.png here.
#
#   [END=t] [WORK=dir] [REFERENCE=case] benchmarks/adaptivity/run.sh \
#     [BUILD_DIR] [JOBS] [TIME_LIMIT_S]
#
# JOBS runs share the machine (default 2, one core each); the wall times of
# concurrent runs are comparable with each other, not with an idle machine.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)

# name degree global cortex adaptive max_level
# (longest first, so that the parallel lanes finish together)
cases="U5 1 5 2 0 0
A7 1 3 0 1 7
U4 1 4 2 0 0
A6 1 3 0 1 6
U3q2 2 3 2 0 0
A6q2 2 3 0 1 6
U3 1 3 2 0 0"
reference=${REFERENCE:-U5}

run_one() {
  name=$1 degree=$2 global=$3 cortex=$4 adaptive=$5 level=$6
  dir="$work/$name"
  rm -rf "$dir" && mkdir -p "$dir"
  sed -e "s/set Global refinements *= *[0-9]*/set Global refinements = $global/" \
      -e "s/set Cortex refinements *= *[0-9]*/set Cortex refinements = $cortex/" \
      -e "s/set Max iterations *= *[0-9]*/set Max iterations = 15/" \
      -e "/^subsection Output/,\$d" "$top/parameter_files/default.prm" > "$dir/case.prm"
  cat >> "$dir/case.prm" <<PRM
subsection Output
  set Interval = 0
  set Write solution = false
  set Write PNG = false
end
subsection Discretization
  set Polynomial degree = $degree
end
subsection Time integration
  set End time = $end
  set Minimum step = 1e-7
  set Max cutbacks = 20
end
PRM
  if [ "$adaptive" = 1 ]; then
    cat >> "$dir/case.prm" <<PRM
subsection Adaptive refinement
  set Enable = true
  set Criteria = layer, sulcus
  set Interval = 5
  set Maximum level = $level
end
PRM
  fi
  t0=$(date +%s.%N)
  timeout "$limit" "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" > "$dir/log" 2>&1
  echo $? > "$dir/exit"
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}' > "$dir/wall"
}

# One case (the script calls itself through xargs for the parallel runs).
if [ "${1:-}" = --one ]; then
  shift
  run_one "$@"
  exit 0
fi

build=${1:-$top/build}
jobs=${2:-2}
limit=${3:-1800}
work=${WORK:-$here/runs}
end=${END:-1}
export build limit work end
mkdir -p "$work"
if [ "${SKIP_RUNS:-0}" != 1 ]; then
  echo "$cases" | xargs -P "$jobs" -L 1 "$0" --one
fi

# One row per case: the last accepted state and the errors against the
# reference at t = END (a run that stopped early has no error entries).
ref="$work/$reference/out"
suffix=""
[ "$end" = 1 ] || suffix="_t$end"
results="$here/results$suffix.csv"
echo "case,degree,adaptive,t_reached,exit,final_cells,final_dofs,max_dofs,steps,wall_s,gi,energy,gi_error,energy_error,surface_mean_distance,surface_max_distance,onset_t,onset_error,gi_0.4,gi_0.4_error" > "$results"
# The folding onset (first t with GI > 1.01) and GI at t = 0.4, both
# interpolated linearly between accepted steps: the quantities that
# converge under refinement before self-contact (doc/verification.md).
onset_and_gi() {
  awk -F, 'NR > 1 {
      if (!o && $13 > 1.01) { o = pt + (1.01 - pg) * ($3 - pt) / ($13 - pg) }
      if (!g && $3 >= 0.4 && pt < 0.4) { g = pg + (0.4 - pt) * ($13 - pg) / ($3 - pt) }
      pt = $3; pg = $13 }
    END { printf "%.5g,%.5g", o, g }' "$1"
}
ref_extra=$(onset_and_gi "$ref/statistics.csv")
echo "$cases" | while read -r name degree global cortex adaptive level; do
  dir="$work/$name"
  [ -f "$dir/out/statistics.csv" ] || continue
  row=$(awk -F, 'NR > 1 { t = $3; c = $5; d = $6; if ($6 > m) m = $6; s = $1; gi = $13; e = $10 }
    END { printf "%s,%d,%d,%d,%d,%s,%s", t, c, d, m, s, gi, e }' "$dir/out/statistics.csv")
  rgi=$(awk -F, 'NR > 1 { gi = $13 } END { print gi }' "$ref/statistics.csv")
  re=$(awk -F, 'NR > 1 { e = $10 } END { print e }' "$ref/statistics.csv")
  extra=$(onset_and_gi "$dir/out/statistics.csv")
  if [ "$(cat "$dir/exit")" = 0 ]; then
    dist=$(python3 "$here/surface_distance.py" "$dir/out/surface-final.vtu" "$ref/surface-final.vtu")
  else
    dist=","
  fi
  echo "$row" | awk -F, -v n="$name" -v p="$degree" -v a="$adaptive" -v x="$(cat "$dir/exit")" \
    -v w="$(cat "$dir/wall")" -v rgi="$rgi" -v re="$re" -v dist="$dist" \
    -v extra="$extra" -v ref_extra="$ref_extra" '
    function rel(a, b) { return (a - b < 0 ? b - a : a - b) / b }
    { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%.1f,%s,%s,", n, p, a, $1, x, $2, $3, $4, $5, w, $6, $7
      if (x == 0) printf "%.4g,%.4g,%s,", rel($6, rgi), rel($7, re), dist
      else printf ",,,,"
      split(extra, e, ","); split(ref_extra, r, ",")
      printf "%s,%s,", e[1], (e[1] > 0 ? sprintf("%.4g", rel(e[1], r[1])) : "")
      printf "%s,%s\n", e[2], (e[2] > 0 ? sprintf("%.4g", rel(e[2], r[2])) : "") }' >> "$results"
done
cat "$results"

if command -v gnuplot > /dev/null; then
  for x in dofs time; do
    col=8; label="maximum number of DoFs"
    [ "$x" = time ] && { col=10; label="wall time [s]"; }
    gnuplot <<GP
set terminal pngcairo size 900,600
set output "$here/error_vs_$x$suffix.png"
set datafile separator ","
set logscale xy
set key top right
set xlabel "$label"
set ylabel "relative error at t = $end (reference $reference)"
set title "2D disk, paper parameters: uniform-graded (U) vs adaptive (A) meshes"
plot "< awk -F, 'NR > 1 && \$3 == 0 && \$1 != \"$reference\"' $results" using $col:13 with points pt 7 ps 1.5 title "graded, GI", \
     "< awk -F, 'NR > 1 && \$3 == 1 && \$1 != \"$reference\"' $results" using $col:13 with points pt 5 ps 1.5 title "adaptive, GI", \
     "< awk -F, 'NR > 1 && \$3 == 0 && \$1 != \"$reference\"' $results" using $col:14 with points pt 6 ps 1.5 title "graded, energy", \
     "< awk -F, 'NR > 1 && \$3 == 1 && \$1 != \"$reference\"' $results" using $col:14 with points pt 4 ps 1.5 title "adaptive, energy"
GP
  done
fi
