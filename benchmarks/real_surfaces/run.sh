#!/bin/sh
# Shape index and rescaled mean curvature of the real brain surfaces in
# SULCUS_DATA_DIR (default ../shared/data next to the source tree): for each
# surface the SI and H~ histograms (CSV and PNG; H~ with the paper's
# mean +- 1 sigma clipping and without clipping), a picture coloured by SI,
# and one row of results.csv with GI, SI class fractions and histogram
# peaks. Everything is written next to this script.
#
#   benchmarks/real_surfaces/run.sh [BUILD_DIR] [DATA_DIR]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
data=${2:-$here/../../../shared/data}
morph="$build/sulcus-morph"
field() { tr ',{}' '\n\n\n' | sed -n "s/^\"$1\":\(.*\)$/\1/p" | head -n 1; }
list() { sed -n "s/.*\"$1\":\[\([^]]*\)\].*/\1/p" | tr ',' ' '; }

echo "surface,n_vertices,genus,gyrification_index,si_peak_1,si_peak_2,h_rescaled_peak_sigma1,h_rescaled_peak_percentile5,h_rescaled_peak_unclipped,sulcal_pit,sulcal_saddle,saddle,gyral_saddle,gyral_node" \
  > "$here/results.csv"
for f in "$data"/yin2025/*.off "$data"/yin2025/*.ply; do
  name=$(basename "$f" | sed 's/\.[^.]*$//')
  "$morph" stats "$f" --repair --json > "$here/$name.json"
  "$morph" stats "$f" --repair --json --clip percentile:5 > "$here/$name.p5.json"
  "$morph" histogram "$f" --repair --field SI --out "$here/$name-si.csv" \
    --png "$here/$name-si.png" > /dev/null
  "$morph" histogram "$f" --repair --field Hrescaled \
    --out "$here/$name-hrescaled.csv" --png "$here/$name-hrescaled.png" > /dev/null
  "$morph" curvature "$f" --repair --png "$here/$name-si-picture.png" \
    --view z > /dev/null
  j="$here/$name.json"
  set -- $(list si_peaks < "$j")
  echo "$name,$(field n_vertices < "$j"),$(field genus < "$j"),$(field gyrification_index < "$j"),$1,${2:-},$(list h_rescaled_peak < "$j"),$(list h_rescaled_peak < "$here/$name.p5.json"),$(list h_rescaled_peak_unclipped < "$j"),$(field sulcal_pit < "$j"),$(field sulcal_saddle < "$j"),$(field saddle < "$j"),$(field gyral_saddle < "$j"),$(field gyral_node < "$j")" \
    | tee -a "$here/results.csv"
done
