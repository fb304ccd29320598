#!/bin/sh
# The step-wise macaque (parameter_files/macaque_stepwise.prm) and its
# comparison with the real later brains: stage 1 (G85 grown) against G110,
# stage 2 (G110 grown) against G135 (compare.py). Hours on 2 cores at the
# shipped resolution; END shortens both stages (e.g. 0.04 for a check of
# the pipeline).
#
#   benchmarks/staged_comparison/run.sh [BUILD_DIR] [DATA_DIR] [END] [RANKS]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
data=${2:-$here/../../../shared/data}
end=${3:-1}
ranks=${4:-2}
work=$here/runs
mkdir -p "$work"
# The scene with both end times set to END.
sed -e "s/^  set End time     = 1$/  set End time     = $end/" \
    -e "s/^    set Thickness = 0.1 - 0.095\*t$/&\n  end\n  subsection Time integration\n    set End time = $end/" \
    "$here/../../parameter_files/macaque_stepwise.prm" > "$work/macaque_stepwise.prm"
SULCUS_DATA_DIR=$data mpirun -np "$ranks" "$build/sulcus" \
  --output-dir "$work/macaque_stepwise" "$work/macaque_stepwise.prm" \
  > "$work/macaque_stepwise.log"
rm -f "$here/comparison.csv"
python3 "$here/compare.py" "$build/sulcus-morph" "$here" \
  "$work/macaque_stepwise" "$data/yin2025/MacaqueR_G110.ply" \
  "$data/yin2025/MacaqueR_G135.ply"
