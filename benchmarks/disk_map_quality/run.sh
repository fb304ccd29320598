#!/bin/sh
# Quality of the disk maps (sulcus-morph diskmap) on analytic and real
# hemispheres: mean |mu| of the harmonic initial map and of the fast disk
# conformal map, mean and max |angle error|, flipped triangles, vertices
# untangled, area distortion before and after the Möbius correction, and
# the map's time; also the similarity of the human 34-week hemispheres with
# and without landmarks. Writes quality.csv and similarity.csv here.
#
#   benchmarks/disk_map_quality/run.sh BUILD_DIR [DATA_DIR]
. "$(dirname "$0")/../disk_map_setup.sh"
history0() { grep -o '"mean_abs_mu_history":\[[-0-9.e]*' | cut -d[ -f2; }

for level in 3 4 5; do
  "$morph" sample sphere --level $level --out "$work/sphere$level.ply" > /dev/null
done
"$morph" sample ellipsoid --level 4 --out "$work/ellipsoid.ply" > /dev/null
cases="hemisphere_L3:$work/sphere3.ply:z:max:0.5 hemisphere_L4:$work/sphere4.ply:z:max:0.5"
cases="$cases hemisphere_L5:$work/sphere5.ply:z:max:0.5 ellipsoid_cap:$work/ellipsoid.ply:auto"
y="$data/yin2025"
if [ -d "$y" ]; then
  for f in Ferret_P4.off Ferret_adult.ply MacaqueR_G85.ply MacaqueR_G110.ply MacaqueR_G135.ply Human_wk23_whole.off; do
    "$morph" hemisphere "$y/$f" --side left --repair --out "$work/half-$f.ply" > /dev/null 2>&1
    cases="$cases ${f%.*}_left_half:$work/half-$f.ply:auto"
  done
  cases="$cases Human_left_wk34:$y/Human_left_wk34_real.off:auto Human_right_wk34:$y/Human_right_wk34_real.off:auto"
fi

out="$here/quality.csv"
echo "surface,n_faces,harmonic_mean_abs_mu,mean_abs_mu,mean_abs_angle_deg,max_abs_angle_deg,flips,untangled,area_before,area_after,seconds" > "$out"
for c in $cases; do
  name=${c%%:*}; rest=${c#*:}; file=${rest%%:*}; cut=${rest#*:}
  "$morph" diskmap "$file" --cut "$cut" --repair --json --timings 2> /dev/null > "$work/j"
  j="$work/j"
  echo "$name,$(field n_faces < "$j"),$(history0 < "$j"),$(field mean_abs_mu < "$j"),$(field mean_abs_angle_distortion_deg < "$j"),$(field max_abs_angle_distortion_deg < "$j"),$(field flips < "$j"),$(field untangled_vertices < "$j"),$(field area_distortion_before < "$j"),$(field area_distortion_after < "$j"),$(field disk_map < "$j")" | tee -a "$out"
done

if [ -d "$y" ]; then
  out="$here/similarity.csv"
  echo "pair,field,alignment,s_p1,s_p2,s_pinf,null_p1,null_p2,null_pinf,registration_flips,iterations" > "$out"
  lm="$here/../../tests/data/input"
  for field in SI Hrescaled; do
    for align in axis position landmarks; do
      extra="--align $align"
      [ $align = landmarks ] && extra="--landmarks-a $lm/human-wk34-left-landmarks.txt --landmarks-b $lm/human-wk34-right-landmarks.txt"
      # shellcheck disable=SC2086
      "$morph" similarity "$y/Human_left_wk34_real.off" "$y/Human_right_wk34_real.off" --mirror-b y --field $field $extra --json 2> /dev/null > "$work/s"
      echo "human_wk34_left_right,$field,$align,$(field s_p1 < "$work/s"),$(field s_p2 < "$work/s"),$(field s_pinf < "$work/s"),$(field null_p1 < "$work/s"),$(field null_p2 < "$work/s"),$(field null_pinf < "$work/s"),$(grep -o '"registration":{[^}]*' "$work/s" | field flips),$(grep -o '"registration":{[^}]*' "$work/s" | field iterations)" | tee -a "$out"
    done
  done
  for other in MacaqueR_G135.ply Ferret_adult.ply; do
    "$morph" similarity "$y/Human_left_wk34_real.off" "$y/$other" --repair --json 2> /dev/null > "$work/s"
    echo "human_wk34_left_vs_${other%.*},SI,position,$(field s_p1 < "$work/s"),$(field s_p2 < "$work/s"),$(field s_pinf < "$work/s"),$(field null_p1 < "$work/s"),$(field null_p2 < "$work/s"),$(field null_pinf < "$work/s"),," | tee -a "$out"
  done
  for copy in "smooth 1" "noise 0.02" "subdivide 1"; do
    # shellcheck disable=SC2086
    "$morph" perturb "$y/Human_left_wk34_real.off" --$copy --out "$work/copy.ply" > /dev/null
    "$morph" similarity "$y/Human_left_wk34_real.off" "$work/copy.ply" --json 2> /dev/null > "$work/s"
    echo "human_wk34_left_vs_copy_${copy% *},SI,position,$(field s_p1 < "$work/s"),$(field s_p2 < "$work/s"),$(field s_pinf < "$work/s"),$(field null_p1 < "$work/s"),$(field null_p2 < "$work/s"),$(field null_pinf < "$work/s"),," | tee -a "$out"
  done
  # Copies of hemispheres that need no repair (the hemisphere tool's
  # halves of the human 23-week and macaque G135 brains).
  for half in Human_wk23_whole.off MacaqueR_G135.ply; do
    for copy in "smooth 1" "noise 0.02" "subdivide 1"; do
      # shellcheck disable=SC2086
      "$morph" perturb "$work/half-$half.ply" --$copy --out "$work/copy.ply" > /dev/null
      "$morph" similarity "$work/half-$half.ply" "$work/copy.ply" --json 2> /dev/null > "$work/s"
      echo "${half%%_*}_${half#*_}_left_half_vs_copy_${copy% *},SI,position,$(field s_p1 < "$work/s"),$(field s_p2 < "$work/s"),$(field s_pinf < "$work/s"),$(field null_p1 < "$work/s"),$(field null_p2 < "$work/s"),$(field null_pinf < "$work/s"),," | sed 's/\.off_left\|\.ply_left/_left/' | tee -a "$out"
    done
  done
  # The same copies compared vertex by vertex (their numbering is the
  # original's): what a perfect correspondence would score.
  "$morph" curvature "$y/Human_left_wk34_real.off" --out "$work/a.csv" > /dev/null
  for copy in "smooth 1" "noise 0.02"; do
    # shellcheck disable=SC2086
    "$morph" perturb "$y/Human_left_wk34_real.off" --$copy --out "$work/copy.ply" > /dev/null
    "$morph" curvature "$work/copy.ply" --out "$work/b.csv" > /dev/null
    s=$(paste -d, "$work/a.csv" "$work/b.csv" | awk -F, 'NR > 1 { d = $8 - $18; s += d < 0 ? -d : d; n++ } END { printf "%.4f", 1 - s / (2 * n) }')
    echo "human_wk34_left_vs_copy_${copy% *}_identity,SI,identity,$s,,,,,,," | tee -a "$out"
  done
fi
