#!/bin/sh
# A shipped brain scene with cortex layers, explicit dynamics and
# self-contact (parameter_files/SCENE.prm: macaque_g85, human_wk23) on 2
# ranks to t = END, its input surface smoothed by SMOOTHING Taubin passes
# (the files' own value: 10). Writes NAME.csv, one row per reported step
# (rows.sh), and appends to brain_summary.csv the cells, mesh time, time
# stepping time, leapfrog steps, cut-backs and GI at the end; the final
# surface goes to NAME.ply and the screen output to NAME.log.
# doc/benchmarks.md reads them.
#
#   benchmarks/explicit/brain.sh BUILD_DIR DATA_DIR SCENE [END] [SMOOTHING] [NAME]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=$1
export SULCUS_DATA_DIR=$2
scene=$3
end=${4:-1}
smoothing=${5:-10}
name=${6:-$scene}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
. "$here/rows.sh"

sed -e "s/^\( *set Surface smoothing *=\).*/\1 $smoothing/" \
    -e "s/^\( *set End time *=\).*/\1 $end/" \
    "$top/parameter_files/$scene.prm" > "$work/case.prm"
# A run that stops (exit 3: cut-backs exhausted) is recorded up to there.
mpirun -np 2 "$build/sulcus" --output-dir "$work/out" "$work/case.prm" \
  > "$work/log" 2>&1 || echo "sulcus stopped with exit code $?" >> "$work/log"
echo "smoothing,$explicit_rows_header" > "$here/$name.csv"
explicit_rows "$smoothing" "$work/log" "$work/out" >> "$here/$name.csv"
cp "$work/out/surface-final.ply" "$here/$name.ply"
[ -f "$here/brain_summary.csv" ] \
  || echo "name,scene,smoothing,end,cells,mesh_s,stepping_s,leapfrog_steps,cutbacks,gyrification_index" \
       > "$here/brain_summary.csv"
cells=$(sed -n 's/^sulcus: 3D, Q1, \([0-9]*\) cells.*/\1/p' "$work/log" | head -1)
gi=$(tail -1 "$here/$name.csv" | cut -d, -f6)
echo "$name,$scene,$smoothing,$end,$cells,$(explicit_totals "$work/log" "$work/out"),$gi" \
  | tee -a "$here/brain_summary.csv"
cp "$work/log" "$here/$name.log"
