#!/bin/sh
# Solver speed study: wall time, Newton and linear iterations per step and
# assembly throughput for the 2D disk and the 3D ellipsoid, on the smooth
# part of the growth path (t <= 0.2, before the snap, so that every run
# does the same work), as the mesh is refined, for the direct solver and
# for CG + ML AMG. Each configuration runs REPEAT times (default 3); the
# median wall time is reported. Writes results.csv and results.png here.
#
#   benchmarks/solver_speed/run.sh [BUILD_DIR] [REPEAT]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
repeat=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "dim,np,global_refinements,solver,n_dofs,steps,newton_per_step,linear_per_newton,median_wall_s,assembly_dofs_per_s_per_core" > "$here/results.csv"

# case: dim np refinements solver base-prm
run_case() {
  dim=$1 np=$2 ref=$3 solver=$4 base=$5
  prm="$work/case.prm"
  sed -e "s/set Global refinements *= *[0-9]*/set Global refinements = $ref/" \
      -e "/^  set Type = \(cg\|direct\|auto\)$/d" -e "/^  set Interval = /d" "$base" > "$prm"
  cat >> "$prm" <<PRM
subsection Linear solver
  set Type = $solver
end
subsection Time integration
  set End time = 0.2
end
subsection Output
  set Interval = 0
  set Write solution = false
  set Write surface = false
  set Write PNG = false
end
PRM
  times=""
  for r in $(seq "$repeat"); do
    rm -rf "$work/out"
    start=$(date +%s.%N)
    mpirun -np "$np" --oversubscribe "$build/sulcus" --output-dir "$work/out" "$prm" > "$work/log" 2>&1 ||
      { echo "run failed ($dim D, refinement $ref, $solver):"; tail -n 5 "$work/log"; exit 1; }
    end=$(date +%s.%N)
    times="$times $(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')"
  done
  median=$(echo $times | tr ' ' '\n' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  awk -F, -v dim="$dim" -v np="$np" -v ref="$ref" -v solver="$solver" -v wall="$median" '
    NR > 1 && $1 > 0 { steps++; newton += $7; linear += $8; dofs = $6 }
    END { printf "%s,%s,%s,%s,%d,%d,%.2f,%.2f,%.3f,", dim, np, ref, solver, dofs, steps, newton/steps, linear/newton, wall }' \
    "$work/out/statistics.csv" >> "$here/results.csv"
  # Assembly throughput: DoFs assembled per second of "assemble tangent",
  # per core.
  awk -v np="$np" -v dofs="$(awk -F, 'NR==2 {print $6}' "$work/out/statistics.csv")" '
    /\| assemble tangent/ { calls = $3; t = $4; sub(/s/, "", t) }
    END { printf "%.0f\n", dofs * calls / t / np }' FS='|' "$work/log" | tr -d ' ' >> "$here/results.csv"
  tail -n 1 "$here/results.csv"
}

for ref in 3 4 5; do
  for solver in direct cg; do
    run_case 2 1 "$ref" "$solver" "$top/parameter_files/default.prm"
  done
done
# A sparse LU of the 3D ellipsoid at refinement 2 (57k DoFs) takes
# minutes: the direct solver is only timed at refinement 1.
run_case 3 2 1 direct "$top/parameter_files/ellipsoid_3d.prm"
for ref in 1 2; do
  run_case 3 2 "$ref" cg "$top/parameter_files/ellipsoid_3d.prm"
done

if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal png size 900,600
set output "$here/results.png"
set datafile separator ","
set logscale xy
set xlabel "DoFs"
set ylabel "median wall time to t = 0.2 [s]"
set key top left
plot "< grep '^2,.*,direct,' $here/results.csv" using 5:9 with linespoints title "2D direct", \
     "< grep '^2,.*,cg,' $here/results.csv" using 5:9 with linespoints title "2D CG+AMG", \
     "< grep '^3,.*,direct,' $here/results.csv" using 5:9 with linespoints title "3D direct (2 ranks)", \
     "< grep '^3,.*,cg,' $here/results.csv" using 5:9 with linespoints title "3D CG+AMG (2 ranks)"
GP
fi
