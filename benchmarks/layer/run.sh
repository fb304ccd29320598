#!/bin/sh
# Layer on an equally stiff substrate (parameter_files/layer_substrate_2d.prm:
# h = 0.05, K = 5 mu, ratio schedule g = 1 + 2 t, periodic sides, eta =
# 0.01, energy globalisation so that the runs can cross the snap):
#  - onset under refinement: period 10 h, Cortex refinements 2, 3, 4
#    (cell size at the top h/6.4, h/12.8, h/25.6);
#  - crease spacing: periods 10 h, 20 h and 40 h at the middle level.
# Surfaces every 0.05 in t. summarise.py then writes results.csv here (onset,
# snap, creases past the onset and at the end). A run that cannot cross a
# snap ends with exit code 3 and is summarised up to its last state;
# LIMIT (seconds, default 1200) stops a run that crawls.
#
#   benchmarks/layer/run.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
work=${WORK:-$here/runs}
limit=${LIMIT:-1200}
results=${RESULTS:-$here/results.csv}
mkdir -p "$work"
cases=${CASES:-"R2W10 2 10
R3W10 3 10
R4W10 4 10
R3W20 3 20
R3W40 3 40"}

echo "$cases" | while read -r name cortex period; do
  dir="$work/$name"
  rm -rf "$dir" && mkdir -p "$dir"
  width=$(python3 -c "print($period * 0.05)")
  sed -e "s/set Cortex refinements *= *[0-9]*/set Cortex refinements      = $cortex/" \
      -e "s/set Width *= *.*/set Width            = $width/" \
      -e "s/set Interval = 0.1/set Interval = 0.05/" \
      "$top/parameter_files/layer_substrate_2d.prm" > "$dir/case.prm"
  timeout "$limit" "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" \
    > "$dir/log.txt" 2>&1 < /dev/null || echo "$name: stopped (exit $?)"
done
python3 "$here/summarise.py" "$work" > "$results"
cat "$results"
