#!/bin/sh
# sulcus' Newton (residual and energy globalisations) against SUNDIALS
# KINSOL (Newton/Globalisation = kinsol; setup interval 1 = Newton, 10 =
# KINSOL's modified Newton) on the same equations, one case after another
# so that the timings do not disturb each other:
#  - fold_disk: tests/fold_disk_2d.prm (3,850 DoFs, direct, to t = 0.4),
#    REPEATS runs each (default 3), median wall time;
#  - ellipsoid_coarse: parameter_files/ellipsoid_3d_coarse.prm (9,843 DoFs,
#    CG + AMG, 2 ranks, to t = 1);
#  - default_2d: parameter_files/default.prm (12,434 DoFs, direct, to t = 1).
# Only the Globalisation line differs between the runs of a case. LIMIT
# (seconds, default 1800) stops a run that crawls. summarise.py writes
# results.csv here.
#
#   benchmarks/nonlinear_solvers/run.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
work=${WORK:-$here/runs}
limit=${LIMIT:-1800}
repeats=${REPEATS:-3}
results=${RESULTS:-$here/results.csv}
mpirun=${MPIRUN:-mpirun}
mkdir -p "$work"
cases=${CASES:-"fold_disk tests/fold_disk_2d.prm 1 $repeats residual,energy,kinsol,kinsol10
ellipsoid_coarse parameter_files/ellipsoid_3d_coarse.prm 2 1 residual,energy,kinsol,kinsol10
default_2d parameter_files/default.prm 1 1 residual,energy,kinsol"}

echo "$cases" | while read -r name prm ranks runs solvers; do
  for solver in $(echo "$solvers" | tr ',' ' '); do
    case $solver in
      kinsol10) lines="  set Globalisation = kinsol\n  set KINSOL setup interval = 10" ;;
      *) lines="  set Globalisation = $solver" ;;
    esac
    run=1
    while [ "$run" -le "$runs" ]; do
      dir="$work/$name/$solver/$run"
      rm -rf "$dir" && mkdir -p "$dir"
      sed -e '/set Globalisation/d' -e '/set KINSOL setup interval/d' \
          -e "s/^subsection Newton\$/subsection Newton\n$lines/" \
          -e 's/set Write solution *= *true/set Write solution = false/' \
          "$top/$prm" > "$dir/case.prm"
      start=$(date +%s.%N)
      status=0
      launcher=
      [ "$ranks" -gt 1 ] && launcher="$mpirun -np $ranks"
      # $launcher is split into words on purpose (empty: run directly).
      timeout "$limit" $launcher "$build/sulcus" --output-dir "$dir/out" \
        "$dir/case.prm" > "$dir/log.txt" 2>&1 < /dev/null || status=$?
      end=$(date +%s.%N)
      echo "$status $(python3 -c "print($end - $start)")" > "$dir/run.txt"
      echo "$name $solver run $run: exit $status"
      run=$((run + 1))
    done
  done
done
python3 "$here/summarise.py" "$work" > "$results"
cat "$results"
