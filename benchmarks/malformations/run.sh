#!/bin/sh
# Malformations of cortical thickness on the 2D disk of the default scene
# (parameter_files/default.prm: human h = 0.05 - 0.03 t, rate schedule,
# self-contact): the same disk with the cortex twice as thick
# (lissencephaly, h = 0.1 - 0.06 t) and half as thick (polymicrogyria,
# h = 0.025 - 0.015 t), all three on one mesh (G GLOBAL C CORTEX, the
# refined band 0.15 deep in each), so that a change in the folds comes from
# the cortex, not from the cells. summarise.py counts the folds of every
# output outline and writes results.csv here.
#
#   benchmarks/malformations/run.sh [BUILD_DIR]
#
# GLOBAL, CORTEX (4, 2: the default mesh), END (0.6), RANKS (2), CASES
# (all three) and WORK (runs/) select the study.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
work=${WORK:-$here/runs}
global=${GLOBAL:-4}
cortex=${CORTEX:-2}
end=${END:-0.6}
ranks=${RANKS:-2}
cases=${CASES:-"normal:0.05:0.03 lissencephaly:0.1:0.06 polymicrogyria:0.025:0.015"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work"

for case in $cases; do
  name=${case%%:*}
  rest=${case#*:}
  h0=${rest%:*}
  slope=${rest#*:}
  depth=$(awk -v h="$h0" 'BEGIN { print 0.15 / h }')
  dir="$work/$name-G${global}C${cortex}"
  rm -rf "$dir" && mkdir -p "$dir"
  sed -e "s/set Global refinements *=.*/set Global refinements = $global/" \
      -e "s/set Cortex refinements *=.*/set Cortex refinements = $cortex/" \
      -e "s/set Cortex refinement depth *=.*/set Cortex refinement depth = $depth/" \
      -e "s/set Thickness = .*/set Thickness = $h0 - $slope*t/" \
      -e "s/^subsection Time integration$/&\n  set End time     = $end/" \
      "$top/parameter_files/default.prm" > "$dir/case.prm"
  start=$(date +%s)
  status=0
  mpirun -np "$ranks" "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" \
    > "$dir/log.txt" 2>&1 < /dev/null || status=$?
  echo "$status $(($(date +%s) - start))" > "$dir/run.txt"
  echo "$name G${global}C${cortex}: exit $status, $(($(date +%s) - start)) s"
done
python3 "$here/summarise.py" "$work" > "$here/results.csv"
cat "$here/results.csv"
