#!/bin/sh
# Peak resident memory of a quasi-static and an explicit run of the 3D
# ellipsoid at 0.11 M and 0.75 M cells and (explicit only: the
# quasi-static run would need about 18 GB there) 0.86 M cells (global
# and cortex refinements of ellipsoid_3d.prm / ellipsoid_3d_explicit.prm,
# 3+2, 4+2 and 5+1), and of `--mesh-only` on the same three meshes (what
# the mesh costs by itself), on NP ranks: every rank runs under
# /usr/bin/time, and the peaks of the ranks are summed. A quasi-static run
# takes its first step (Newton with CG + ML AMG; one tangent, its
# preconditioner and the solves) and stops with a checkpoint
# (--stop-after-step); an explicit run two reported steps (about 20
# leapfrog steps and a Lanczos estimate, with self-contact) to its end
# time without a checkpoint (`explicit`), or stops after them with one
# (`explicit_checkpoint`: the save's buffers on top). No solution output. Writes results.csv: case, refinements, cells, DoFs,
# wall time, summed peak, peak per cell and per DoF, the increment per
# cell between consecutive sizes (what a cell costs beyond the program's
# fixed footprint of libraries and buffers), and the per-cell memory of
# the triangulation, the DoF handler, the constraints, the material
# points, the matrix-free force data and the time integrator (its vectors,
# matrices and preconditioner) from the run's last "memory:" line. CASES
# picks the runs, RESULTS names the table (default results.csv).
# doc/benchmarks.md, "Memory per cell", reads it.
#
#   [CASES="quasi_static explicit explicit_checkpoint mesh_only"] [RESULTS=results.csv] \
#     benchmarks/memory/run.sh [BUILD_DIR] [NP]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
np=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# "global cortex" refinement pairs
quasi_static_sizes="3 2
4 2"
explicit_sizes="3 2
4 2
5 1"
cases=${CASES:-quasi_static explicit explicit_checkpoint mesh_only}
results=$here/${RESULTS:-results.csv}

echo "case,global_refinements,cortex_refinements,cells,dofs,wall_s,peak_mb,bytes_per_cell,bytes_per_dof,increment_bytes_per_cell,triangulation_bytes_per_cell,dof_handler_bytes_per_cell,constraints_bytes_per_cell,material_points_bytes_per_cell,matrix_free_bytes_per_cell,integrator_bytes_per_cell" \
  > "$results"
for case in $cases; do
  prm=ellipsoid_3d.prm
  how="--stop-after-step 1"
  sizes=$quasi_static_sizes
  if [ "$case" != quasi_static ]; then
    prm=ellipsoid_3d_explicit.prm
    how="--stop-after-step 2"
    sizes=$explicit_sizes
  fi
  [ "$case" = mesh_only ] && how=--mesh-only
  end_time=""
  if [ "$case" = explicit ]; then
    how=""
    end_time=0.02
  fi
  last_cells=""
  last_bytes=""
  echo "$sizes" | while read -r g c; do
    sed -e "s/^\( *set Global refinements *=\).*/\1 $g/" \
        -e "s/^\( *set Cortex refinements *=\).*/\1 $c/" \
        -e "${end_time:+s/^\( *set End time *=\).*/\1 $end_time/}" \
        "$top/parameter_files/$prm" > "$work/case.prm"
    printf 'subsection Output\n  set Write solution = false\n  set Write surface = false\nend\n' \
      >> "$work/case.prm"
    rm -rf "$work/out" "$work"/mem.*
    start=$(date +%s.%N)
    mpirun -np "$np" sh -c \
      'exec /usr/bin/time -f %M -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' \
      "$work/mem" "$build/sulcus" --output-dir "$work/out" \
      $how "$work/case.prm" < /dev/null > "$work/log" 2>&1 || true
    end=$(date +%s.%N)
    kb=$(cat "$work"/mem.* | awk '{ s += $1 } END { print s }')
    # Cells and DoFs from the log's "N cells, D dofs" line, the
    # structures from its last "memory:" line.
    cells=$(sed -n 's/^sulcus: .* \([0-9]*\) cells, \([0-9]*\) dofs.*/\1,\2/p' "$work/log" | tail -n 1)
    parts=$(grep '^memory:' "$work/log" | tail -n 1 |
            sed 's/.*triangulation \([0-9]*\) B, DoF handler \([0-9]*\) B, constraints \([0-9]*\) B, material points \([0-9]*\) B, matrix-free force \([0-9]*\) B, integrator \([0-9]*\) B.*/\1,\2,\3,\4,\5,\6/')
    n=${cells%,*}
    bytes=$((kb * 1024))
    inc=""
    [ -n "$last_cells" ] && inc=$(( (bytes - last_bytes) / (n - last_cells) ))
    echo "$case,$g,$c,$cells,$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }'),$((kb / 1024)),$((bytes / n)),$(awk -v b="$bytes" -v d="${cells#*,}" 'BEGIN { printf "%d", b / d }'),$inc,$parts" \
      | tee -a "$results"
    last_cells=$n
    last_bytes=$bytes
  done
done
