#!/bin/sh
# The default 2D disk (parameter_files/default.prm: paper human parameters,
# rate schedule) grown to t = 1 on the graded meshes G3 C2, G4 C2 (the
# shipped one) and G4 C3 with the energy globalisation (as default.prm; Newton ≤ 40), one
# after another on one core, to measure how the number of folds and GI(1)
# converge under refinement of the surface layer. LIMIT (seconds, default
# 14400) stops a run that crawls. summarise.py writes results.csv here.
#
#   benchmarks/disk_2d/run.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
work=${WORK:-$here/runs}
limit=${LIMIT:-14400}
results=${RESULTS:-$here/results.csv}
meshes=${MESHES:-"3,2 4,2 4,3"}
mkdir -p "$work"

for mesh in $meshes; do
  global=${mesh%,*}
  cortex=${mesh#*,}
  dir="$work/G${global}C${cortex}"
  rm -rf "$dir" && mkdir -p "$dir"
  sed -e "s/set Global refinements *=.*/set Global refinements = $global/" \
      -e "s/set Cortex refinements *=.*/set Cortex refinements = $cortex/" \
      -e "s/set Max iterations *=.*/set Max iterations = 40/" \
      "$top/parameter_files/default.prm" > "$dir/case.prm"
  start=$(date +%s.%N)
  status=0
  timeout "$limit" "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" \
    > "$dir/log.txt" 2>&1 < /dev/null || status=$?
  end=$(date +%s.%N)
  echo "$status $(python3 -c "print($end - $start)")" > "$dir/run.txt"
  echo "G${global}C${cortex}: exit $status"
done
python3 "$here/summarise.py" "$work" > "$results"
cat "$results"
