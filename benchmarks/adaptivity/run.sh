#!/bin/sh
# Work-precision study of adaptive refinement (issue: adaptivity): the 2D
# disk with the paper's human parameters (parameter_files/default.prm:
# h = 0.05 - 0.03 t, stiffness ratio 1, K = 5 mu, rate schedule alpha = 1.9)
# grown to t = 1 on static graded meshes (global refinements + cortex
# refinements, the shipped way) and with adaptive refinement (layer +
# sulcus criteria, 3 cells across h(t)), Q1 and Q2. Every run uses the same
# step control. Error measures at t = 1 against a reference run (the
# finest that finishes; chosen with REFERENCE): GI, elastic energy and the
# distance between the deformed outer boundaries (mean and maximum, both
# directions, surface_distance.py). Writes results.csv and the plots
# error_vs_dofs.png and error_vs_time.png here.
#
#   benchmarks/adaptivity/run.sh [BUILD_DIR] [JOBS] [TIME_LIMIT_S]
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
subsection Time stepping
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
  start=$(date +%s.%N)
  timeout "$limit" "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" > "$dir/log" 2>&1
  echo $? > "$dir/exit"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN {print b - a}' > "$dir/wall"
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
export build limit work
mkdir -p "$work"
if [ "${SKIP_RUNS:-0}" != 1 ]; then
  echo "$cases" | xargs -P "$jobs" -L 1 "$0" --one
fi

# One row per case: the last accepted state and the errors against the
# reference at t = 1.
ref="$work/$reference/out"
echo "case,degree,adaptive,t_reached,exit,final_cells,final_dofs,max_dofs,steps,wall_s,gi,energy,gi_error,energy_error,surface_mean_distance,surface_max_distance" > "$here/results.csv"
echo "$cases" | while read -r name degree global cortex adaptive level; do
  dir="$work/$name"
  [ -f "$dir/out/statistics.csv" ] || continue
  row=$(awk -F, 'NR > 1 { t = $3; c = $5; d = $6; if ($6 > m) m = $6; s = $1; gi = $13; e = $10 }
    END { printf "%s,%d,%d,%d,%d,%s,%s", t, c, d, m, s, gi, e }' "$dir/out/statistics.csv")
  rgi=$(awk -F, 'NR > 1 { gi = $13 } END { print gi }' "$ref/statistics.csv")
  re=$(awk -F, 'NR > 1 { e = $10 } END { print e }' "$ref/statistics.csv")
  dist=$(python3 "$here/surface_distance.py" "$dir/out/surface-final.vtu" "$ref/surface-final.vtu")
  echo "$row" | awk -F, -v n="$name" -v p="$degree" -v a="$adaptive" -v x="$(cat "$dir/exit")" \
    -v w="$(cat "$dir/wall")" -v rgi="$rgi" -v re="$re" -v dist="$dist" '
    { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%.1f,%s,%s,%.4g,%.4g,%s\n", n, p, a, $1, x, $2, $3, $4, $5, w, $6, $7,
        ($6 - rgi < 0 ? rgi - $6 : $6 - rgi) / rgi, ($7 - re < 0 ? re - $7 : $7 - re) / re, dist }' >> "$here/results.csv"
done
cat "$here/results.csv"

if command -v gnuplot > /dev/null; then
  for x in dofs time; do
    col=8; label="maximum number of DoFs"
    [ "$x" = time ] && { col=10; label="wall time [s]"; }
    gnuplot <<GP
set terminal pngcairo size 900,600
set output "$here/error_vs_$x.png"
set datafile separator ","
set logscale xy
set key top right
set xlabel "$label"
set ylabel "relative error at t = 1 (reference $reference)"
set title "2D disk, paper parameters: uniform-graded (U) vs adaptive (A) meshes"
plot "< awk -F, 'NR > 1 && \$3 == 0 && \$1 != \"$reference\"' $here/results.csv" using $col:13 with points pt 7 ps 1.5 title "graded, GI", \
     "< awk -F, 'NR > 1 && \$3 == 1 && \$1 != \"$reference\"' $here/results.csv" using $col:13 with points pt 5 ps 1.5 title "adaptive, GI", \
     "< awk -F, 'NR > 1 && \$3 == 0 && \$1 != \"$reference\"' $here/results.csv" using $col:14 with points pt 6 ps 1.5 title "graded, energy", \
     "< awk -F, 'NR > 1 && \$3 == 1 && \$1 != \"$reference\"' $here/results.csv" using $col:14 with points pt 4 ps 1.5 title "adaptive, energy"
GP
  done
fi
