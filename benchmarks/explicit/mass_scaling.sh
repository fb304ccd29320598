#!/bin/sh
# The effect of mass scaling on an explicit result: the 3D ellipsoid of
# ellipsoid_3d_explicit.prm (17,388 cells, contact on, 2 ranks) to
# t = END without mass scaling and with `Mass scaling size` = each of
# SIZES (cells whose own largest frequency exceeds that of a cube of that
# edge get the density ρ times the ratio squared), the frequencies those
# of the cells in CONFIG (`Mass scaling configuration`: reference, the
# default, or deformed). Writes NAME.csv: per run and reported step
# (every 0.05 of t) the elastic energy, GI, volume, min J and penetration,
# and NAME_summary.csv: per run the share of cells scaled, the
# added mass, the leapfrog steps, the wall time and the largest relative
# difference of energy and GI to the unscaled run up to END.
# doc/benchmarks.md, "Mass scaling", reads them (mass_scaling.csv: the
# defaults; mass_scaling_deformed.csv: `mass_scaling.sh BUILD 0.5 0.04
# deformed mass_scaling_deformed`).
#
#   benchmarks/explicit/mass_scaling.sh [BUILD_DIR] [END] [SIZES] [CONFIG]
#                                       [NAME]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
end=${2:-0.5}
sizes=${3:-"0.04 0.06"}
config=${4:-reference}
name=${5:-mass_scaling}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "mass_scaling_size,t,elastic_energy,gyrification_index,volume,min_J,max_relative_penetration" \
  > "$here/$name.csv"
echo "mass_scaling_size,scaled_cells,added_mass,leapfrog_steps,wall_s,max_energy_difference,max_gi_difference" \
  > "$here/${name}_summary.csv"
for a in 0 $sizes; do
  sed -e "s/^\( *set End time *=\).*/\1 $end/" \
      -e "/^ *subsection Explicit/a\\
    set Mass scaling size = $a\\
    set Mass scaling configuration = $config" \
      -e 's/^\( *set Interval *=\).*/\1 0/' \
      "$top/parameter_files/ellipsoid_3d_explicit.prm" > "$work/case.prm"
  printf 'subsection Output\n  set Write solution = false\n  set Write surface = false\nend\n' \
    >> "$work/case.prm"
  rm -rf "$work/out"
  start=$(date +%s.%N)
  mpirun -np 2 "$build/sulcus" --output-dir "$work/out" "$work/case.prm" \
    > "$work/log" 2>&1
  stop=$(date +%s.%N)
  awk -F, -v a="$a" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { t = $c["t"] + 0; k = int(t * 20 + 0.5)
      if (k == t * 20 || (t * 20 - k < 1e-6 && k - t * 20 < 1e-6))
        print a "," $c["t"] "," $c["elastic_energy"] "," $c["gyrification_index"] "," \
              $c["volume"] "," $c["min_J"] "," $c["max_relative_penetration"] }' \
    "$work/out/statistics.csv" >> "$here/$name.csv"
  scaled=$(sed -n 's/.*raises the density of \([0-9.e+-]*\) % of the cells.*/\1/p' "$work/log" | head -1)
  added=$(sed -n 's/.* and adds \([0-9.e+-]*\) % to the mass.*/\1/p' "$work/log" | head -1)
  steps=$(awk -F, 'NR > 1 { n += $2 } END { print n }' "$work/out/explicit.csv")
  cp "$work/out/statistics.csv" "$work/stats_$a.csv"
  diff=$(awk -F, '
    FNR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    FILENAME == ARGV[1] { e[$c["t"]] = $c["elastic_energy"]; g[$c["t"]] = $c["gyrification_index"]; next }
    ($c["t"] in e) { de = $c["elastic_energy"] / e[$c["t"]] - 1; dg = $c["gyrification_index"] / g[$c["t"]] - 1
                     if (de < 0) de = -de; if (dg < 0) dg = -dg
                     if (de > me) me = de; if (dg > mg) mg = dg }
    END { printf "%.3g,%.3g", me, mg }' "$work/stats_0.csv" "$work/stats_$a.csv")
  echo "$a,${scaled:-0},${added:-0},$steps,$(awk -v x="$start" -v y="$stop" 'BEGIN { printf "%.1f", y - x }'),$diff" \
    | tee -a "$here/${name}_summary.csv"
done
