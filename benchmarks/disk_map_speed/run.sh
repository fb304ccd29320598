#!/bin/sh
# Speed of sulcus-morph diskmap (fast disk conformal map + Möbius area
# correction) against surface size, on one core: the median of three runs
# of the whole map and of its sparse-solver part (CHOLMOD analysis,
# factorisations and solves), with the mesh sizes and quality numbers.
#
#   benchmarks/disk_map_speed/run.sh BUILD_DIR [DATA_DIR]
#
# Surfaces: hemispheres of the unit sphere (analytic), the human 23-week
# brain (94k faces after the cut) and the human 34-week left hemisphere
# subdivided 1-to-4 two and three times (238k and 951k faces: a real
# brain's shape at the sizes the speed targets name). Writes results.csv
# next to this script.
. "$(dirname "$0")/../disk_map_setup.sh"

"$morph" sample sphere --level 6 --out "$work/sphere6.ply" > /dev/null
"$morph" sample sphere --level 7 --out "$work/sphere7.ply" > /dev/null
cases="sphere6:$work/sphere6.ply:z:max:0.5 sphere7:$work/sphere7.ply:z:max:0.2"
if [ -f "$data/yin2025/Human_wk23_whole.off" ]; then
  left="$data/yin2025/Human_left_wk34_real.off"
  "$morph" perturb "$left" --subdivide 2 --out "$work/left2.ply" > /dev/null
  "$morph" perturb "$left" --subdivide 3 --out "$work/left3.ply" > /dev/null
  cases="$cases human_wk23:$data/yin2025/Human_wk23_whole.off:auto"
  cases="$cases human_left_wk34_x16:$work/left2.ply:auto"
  cases="$cases human_left_wk34_x64:$work/left3.ply:auto"
fi

median() { sort -g | sed -n 2p; }

out="$here/results.csv"
echo "surface,n_faces,disk_map_s,solver_s,mobius_s,mean_abs_mu,mean_abs_angle_deg,flips,untangled,area_before,area_after" > "$out"
for c in $cases; do
  name=${c%%:*}
  rest=${c#*:}
  file=${rest%%:*}
  cut=${rest#*:}
  : > "$work/runs"
  for run in 1 2 3; do
    "$morph" diskmap "$file" --cut "$cut" --json --timings 2> /dev/null > "$work/run$run.json"
    echo "$(field disk_map < "$work/run$run.json") $(field disk_solver < "$work/run$run.json") $(field mobius < "$work/run$run.json")" >> "$work/runs"
  done
  j="$work/run1.json"
  total=$(cut -d' ' -f1 "$work/runs" | median)
  solver=$(cut -d' ' -f2 "$work/runs" | median)
  mobius=$(cut -d' ' -f3 "$work/runs" | median)
  echo "$name,$(field n_faces < "$j"),$total,$solver,$mobius,$(field mean_abs_mu < "$j"),$(field mean_abs_angle_distortion_deg < "$j"),$(field flips < "$j"),$(field untangled_vertices < "$j"),$(field area_distortion_before < "$j"),$(field area_distortion_after < "$j")" | tee -a "$out"
done
