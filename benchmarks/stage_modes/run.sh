#!/bin/sh
# What the start of a stage does to the folds: the default 2D disk
# (parameter_files/default.prm, h = 0.05 - 0.03 t, α = 1.9, contact) grown
# to t = SPLIT as stage 1, then to t = 1 as stage 2 in each way a stage can
# start from the one before:
#   one         no split, one stage to t = 1 (what `continue` reproduces);
#   stress      Start = reset with stress: the deformed body as the new
#               reference, its stress kept, the growth going on from it;
#   stressfree  Start = reset: the same reference without the stress (the
#               paper's step-wise model).
# Stage 2's clock starts at 0, so its thickness is h shifted by SPLIT and
# its End time 1 - SPLIT; the cortical stretch it adds, exp(α (1 - SPLIT)),
# is what the single stage adds after SPLIT. The runs go two at a time on
# one rank each; summarise.py writes results.csv here.
#
#   benchmarks/stage_modes/run.sh [BUILD_DIR] [SPLIT]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
split=${2:-0.5}
work=${WORK:-$here/runs}
mkdir -p "$work"

make_case() {
  # $1: case name, $2: Start of stage 2 (empty: one stage)
  dir="$work/$1"
  rm -rf "$dir" && mkdir -p "$dir"
  if [ -z "$2" ]; then
    cp "$top/parameter_files/default.prm" "$dir/case.prm"
    return
  fi
  rest=$(python3 -c "print(1 - $split)")
  sed -e "s/^  set Initial step = 0.01$/  set End time     = $split\n&/" \
    "$top/parameter_files/default.prm" > "$dir/case.prm"
  cat >> "$dir/case.prm" <<PRM

subsection Stage 2
  set Start = $2
  subsection Cortex
    set Thickness = 0.05 - 0.03*(t + $split)
  end
  subsection Time integration
    set End time = $rest
  end
end
PRM
}

run_case() {
  dir="$work/$1"
  start=$(date +%s.%N)
  status=0
  "$build/sulcus" --output-dir "$dir/out" "$dir/case.prm" > "$dir/log.txt" \
    2>&1 < /dev/null || status=$?
  end=$(date +%s.%N)
  echo "$status $(python3 -c "print($end - $start)")" > "$dir/run.txt"
}

make_case one ""
make_case stress "reset with stress"
make_case stressfree reset
run_case stress &
run_case stressfree &
wait
run_case one
python3 "$here/summarise.py" "$work" "$split" > "$here/results.csv"
cat "$here/results.csv"
