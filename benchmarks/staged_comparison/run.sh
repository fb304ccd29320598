#!/bin/sh
# The macaque grown step-wise (parameter_files/macaque_stepwise.prm: G85
# for one interval, then the G110 MRI stress free for another) and
# continuously (macaque_continuous.prm: G85 through both intervals), and
# their comparison with the real later brains (compare.py): the end of
# each step-wise stage and the continuous run at the end of each interval
# against G110 and G135. INTERVAL (the files' own: 0.17) is the clock time
# of one interval; a small one (e.g. 0.04) checks the pipeline. MODELS
# selects the runs ("stepwise continuous unchanged"; "unchanged" runs
# nothing and compares each real brain with the next, G85 with G110 and
# G110 with G135: the score of a model that does not grow). The run
# folders and logs stay in runs/ (not committed); comparison.csv and the
# pictures are the results. SECOND sets the clock of the second interval
# apart from the first (the step-wise stage 2's duration, the continuous
# run's time after the first interval), and TAG, appended to the names of
# the runs and rows, keeps such a study apart from the shipped one.
#
#   benchmarks/staged_comparison/run.sh [BUILD_DIR] [DATA_DIR] [INTERVAL] [RANKS]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
data=${2:-$here/../../../shared/data}
interval=${3:-0.17}
ranks=${4:-2}
models=${MODELS:-stepwise continuous unchanged}
second=${SECOND:-$interval}
tag=${TAG:-}
work=$here/runs
mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
g110=$data/yin2025/MacaqueR_G110.ply
g135=$data/yin2025/MacaqueR_G135.ply
for model in $models; do
  # The rows of this model replace those of its last run.
  name=macaque_$model$tag
  [ -f "$here/comparison.csv" ] && sed -i "/^$name,/d" "$here/comparison.csv"
  if [ "$model" = unchanged ]; then
    python3 "$here/compare.py" "$build/sulcus-morph" "$here" \
      "$data/yin2025" --name "$name" \
      --surfaces MacaqueR_G85.ply,MacaqueR_G110.ply "$g110" "$g135"
    continue
  fi
  end=$interval
  [ "$model" = continuous ] && end=$(awk -v i="$interval" -v s="$second" 'BEGIN { print i + s }')
  # The stage 2 block gets its own end time (its lines are indented
  # further, so the first expression leaves them alone).
  sed -e "s/^\(  set End time *=\).*/\1 $end/" \
      -e "s/^\(  set Interval *=\).*/\1 $interval/" \
      -e "s/^\(  set Registration *=.*\)$/\1\n  subsection Time integration\n    set End time = $second\n  end/" \
      "$here/../../parameter_files/macaque_$model.prm" > "$work/$name.prm"
  start=$(date +%s)
  SULCUS_DATA_DIR=$data mpirun -np "$ranks" "$build/sulcus" \
    --output-dir "$work/$name" "$work/$name.prm" > "$work/$name.log" 2>&1
  echo "$name: $(($(date +%s) - start)) s" | tee "$work/$name.time"
  if [ "$model" = continuous ]; then
    python3 "$here/compare.py" "$build/sulcus-morph" "$here" \
      "$work/$name" --surfaces surface-00001.ply,surface-final.ply \
      "$g110" "$g135"
  else
    python3 "$here/compare.py" "$build/sulcus-morph" "$here" \
      "$work/$name" "$g110" "$g135"
  fi
done
