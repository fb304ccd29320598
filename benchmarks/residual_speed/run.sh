#!/bin/sh
# The internal force of an explicit step by FEValues, by a loop over
# precomputed shape gradients and by MatrixFree (sulcus-residual-speed, see
# its source), on the 3D ellipsoid of ellipsoid_3d_explicit.prm (17,388
# cells, contact off) with trilinear and triquadratic elements, on 1 and 2
# ranks;
# then the explicit run itself to t = 0.15 (before the first contact) with
# `Matrix-free force` on and off, RUNS times each, alternating. Writes
# results.csv (the force: per element, ranks, method and run, seconds per
# pass as the median of 5 repeats of 20 passes (4 for Q2), the ratio to FEValues
# in the same run) and runs.csv (whole runs: wall time, the timer's
# "assemble residual" section, peak memory, and the final statistics).
# doc/benchmarks.md, "Matrix-free internal force", reads them.
#
#   benchmarks/residual_speed/run.sh [BUILD_DIR] [RUNS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
runs=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake --build "$build" --target sulcus sulcus-residual-speed > /dev/null

prm="$top/parameter_files/ellipsoid_3d_explicit.prm"
# The cells' force alone: no contact term in the passes.
{
  cat "$prm"
  printf 'subsection Contact\n  set Enable = false\nend\n'
} > "$work/q1.prm"
{
  cat "$work/q1.prm"
  printf 'subsection Discretization\n  set Polynomial degree = 2\nend\n'
} > "$work/q2.prm"

echo "element,ranks,run,method,seconds_per_pass,microseconds_per_cell,point_updates_per_second_per_core,relative_difference,extra_bytes_per_cell,speedup_over_fevalues" \
  > "$here/results.csv"
for element in q1 q2; do
  for np in 1 2; do
    r=1
    while [ "$r" -le "$runs" ]; do
      passes=20
      [ "$element" = q1 ] || passes=4 # a FEValues pass of Q2 takes 1.4 s
      mpirun -np "$np" "$build/sulcus-residual-speed" --passes "$passes" \
        --repeats 5 "$work/$element.prm" > "$work/out.csv"
      awk -F, -v e="$element" -v np="$np" -v r="$r" '
        /^#/ || /^method/ { next }
        $1 == "fevalues" { base = $2 }
        { printf "%s,%s,%s,%s,%s,%s,%.4g,%s,%s,%.3f\n", e, np, r, $1, $2,
                 $3 * np, $4 / np, $5, $6, base / $2 }' \
        "$work/out.csv" >> "$here/results.csv"
      r=$((r + 1))
    done
  done
done

# Whole explicit runs before the first contact.
for force in false true; do
  sed -e 's/^\( *set End time *=\).*/\1 0.15/' \
      -e "/^ *subsection Explicit/a\\
    set Matrix-free force = $force" \
      -e 's/^\( *set Interval *=\).*/\1 1/' "$prm" > "$work/run_$force.prm"
done
echo "matrix_free_force,run,wall_s,assemble_residual_s,peak_rss_kb,explicit_steps,elastic_energy,gyrification_index,min_J" \
  > "$here/runs.csv"
r=1
while [ "$r" -le "$runs" ]; do
  for force in false true; do
    rm -rf "$work/out"
    /usr/bin/time -f "%e %M" -o "$work/time" mpirun -np 1 "$build/sulcus" \
      --output-dir "$work/out" "$work/run_$force.prm" > "$work/log" 2>&1
    assemble=$(awk -F'|' '/assemble residual/ { gsub(/[ s]/, "", $4); print $4 }' "$work/log")
    steps=$(awk -F, 'NR > 1 { n += $2 } END { print n }' "$work/out/explicit.csv")
    last=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i }
                    END { print $c["elastic_energy"] "," $c["gyrification_index"] "," $c["min_J"] }' \
           "$work/out/statistics.csv")
    echo "$force,$r,$(awk '{ print $1 "," $2 }' "$work/time" | sed 's/,/,'"$assemble"',/'),$steps,$last" \
      >> "$here/runs.csv"
  done
  r=$((r + 1))
done
cat "$here/results.csv" "$here/runs.csv"
