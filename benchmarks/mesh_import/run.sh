#!/bin/sh
# Import study: every surface of SULCUS_DATA_DIR/yin2025 through
# "sulcus --mesh-only" (read, check, tetrahedralise, split, quality), the
# wall time of importing the 50,000-vertex human surface (median of 3), and
# the distance between the refined boundary and the input surface as the
# imported mesh is refined (the surface snap).
#
#   benchmarks/mesh_import/run.sh [BUILD_DIR] [DATA_DIR]
#
# Writes results.csv (one row per file), timing.csv, hausdorff.csv (whole
# brain), hausdorff_half.csv (right hemisphere, Model = right half) and
# hausdorff_accurate.csv (the whole brain meshed closer to its surface) and
# hausdorff_macaque.csv (a single macaque hemisphere) here.
# PARTS (default "files timing hausdorff half accurate macaque") selects
# what runs.
set -e
parts=${PARTS:-files timing hausdorff half accurate macaque}
want() { case " $parts " in *" $1 "*) return 0 ;; esac; return 1; }
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
export SULCUS_DATA_DIR=$(cd "${2:-$here/../../../shared/data}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A case: FILE SIZE GLOBAL_REFINEMENTS EXTRA_LINES -> work/case.prm
case_prm() {
  cat > "$work/case.prm" <<PRM
set Dimension = 3
subsection Scene
  set Type = mesh
  subsection Mesh
    set File               = \${SULCUS_DATA_DIR}/yin2025/$1
    set Surface cell size  = $2
    set Interior cell size = 0.4
    set Fine band depth    = 0.1
$4
  end
end
subsection Mesh refinement
  set Global refinements = $3
  set Cortex refinements = 0
end
subsection Cortex
  set Thickness = 0.05
end
subsection Output
  set Write solution = false
end
PRM
}

run_case() { # -> work/log, prints seconds
  start=$(date +%s.%N)
  "$build/sulcus" --mesh-only --output-dir "$work/out" "$work/case.prm" \
    > "$work/log" 2>&1 || true
  end=$(date +%s.%N)
  echo "$start $end" | awk '{ printf "%.2f", $2 - $1 }'
}

field() { grep -E "$1" "$work/log" | head -n 1 | sed -E "s/$2/\1/"; }

if want files; then
echo "file,status,repairs,tetrahedra,hexahedra,min_scaled_jacobian,max_aspect_ratio,seconds,message" \
  > "$here/results.csv"
for f in "$SULCUS_DATA_DIR"/yin2025/*; do
  name=$(basename "$f")
  for extra in "" "  set Repair non-manifold edges = true"; do
    case_prm "$name" 0.2 0 "$extra"
    seconds=$(run_case)
    error=$(grep '^sulcus: error:' "$work/log" | sed "s|$SULCUS_DATA_DIR/||; s/,/;/g" || true)
    [ -z "$error" ] && break
    [ -z "$extra" ] && first_error=$error
  done
  repairs=$(grep -E '^mesh import: [0-9]+ (non-manifold|small comp|degenerate|duplicate|pinched|faces flipped|tetrahedra removed)' "$work/log" \
    | sed 's/^mesh import: //; s/,/;/g' | tr '\n' '|' | sed 's/|$//')
  if [ -n "$error" ]; then
    echo "$name,refused,,,,,,$seconds,$error" >> "$here/results.csv"
  else
    status=meshed
    [ -n "$extra" ] && status="meshed with repair (first: $first_error)"
    tets=$(field 'tetrahedra, volume' '^mesh import: [0-9]+ vertices, ([0-9]+) tetrahedra.*')
    hexes=$(field 'split into' '^mesh import: split into ([0-9]+) hexahedra.*')
    sj=$(field '^mesh quality: scaled Jacobian' '^mesh quality: scaled Jacobian ([-0-9.e]+) to.*')
    ar=$(field 'aspect ratio' '.*largest aspect ratio ([0-9.e]+).*')
    echo "$name,$status,$repairs,$tets,$hexes,$sj,$ar,$seconds," >> "$here/results.csv"
  fi
  first_error=
done
fi

# Import time of the human surface, median of 3 (surface size 0.15).
if want timing; then
echo "run,seconds,tetrahedralise_seconds" > "$here/timing.csv"
for r in 1 2 3; do
  case_prm Human_wk23_whole.off 0.15 0 ""
  s=$(run_case)
  t=$(field 'tetrahedralised in' '.*tetrahedralised in ([0-9.e]+) s.*')
  echo "$r,$s,$t" >> "$here/timing.csv"
done
fi

# Boundary fidelity under refinement: the whole brain and its right
# hemisphere (surface size 0.4; the cut plane of the half model runs through
# the interhemispheric fissure), and a single macaque hemisphere.
hausdorff() { # OUTPUT FILE SIZE LEVELS EXTRA_LINES
  echo "global_refinements,cells,boundary_to_input_max,input_to_boundary_max,boundary_to_input_mean,input_to_boundary_mean,part_way_vertices,held_vertices,min_scaled_jacobian,farthest_boundary_vertex,farthest_input_vertex" > "$1"
  for g in $4; do
    case_prm "$2" "$3" "$g" "$5"
    run_case > /dev/null
    cells=$(field 'active cells' '^mesh quality: ([0-9]+) active cells.*')
    off=$(field 'outer boundary at most' '.*outer boundary at most ([0-9.e-]+) .mean.*')
    missed=$(field 'outer boundary at most' '.*input surface at most ([0-9.e-]+) .mean.*')
    off_mean=$(field 'outer boundary at most' '.*outer boundary at most [0-9.e-]+ .mean ([0-9.e-]+). from the input.*')
    missed_mean=$(field 'outer boundary at most' '.*input surface at most [0-9.e-]+ .mean ([0-9.e-]+). from the outer.*')
    # After refinement the snap's line, on the coarse mesh the import's.
    part=$(grep 'refined boundary' "$work/log" | tail -n 1 | sed -E 's/.* ([0-9]+) part of the way.*/\1/')
    held=$(grep 'held back' "$work/log" | tail -n 1 | sed -E 's/.*[ (]([0-9]+) held back.*/\1/')
    sj=$(field '^mesh quality: scaled Jacobian' '^mesh quality: scaled Jacobian ([-0-9.e]+) to.*')
    at_b=$(field 'farthest boundary vertex' '.*farthest boundary vertex at ([^,]*), farthest.*')
    at_i=$(field 'farthest boundary vertex' '.*farthest input vertex at (.*)$')
    echo "$g,$cells,$off,$missed,$off_mean,$missed_mean,${part:-0},${held:-0},$sj,$at_b,$at_i" >> "$1"
  done
}
# Level 2 of the whole brain (1 M cells) takes about 6 GB.
if want hausdorff; then hausdorff "$here/hausdorff.csv" Human_wk23_whole.off 0.4 "0 1 2" ""; fi
if want half; then hausdorff "$here/hausdorff_half.csv" Human_wk23_whole.off 0.4 "0 1 2" "  set Model = right half"; fi
# One hemisphere on its own (no interhemispheric fissure), meshed closer to
# its surface (Surface accuracy 0.05 of the cell size 0.2).
# The whole brain meshed closer to its surface (Surface accuracy 0.02 of
# the cell size 0.4), so that the coarse mesh bridges fewer narrow gaps.
if want accurate; then hausdorff "$here/hausdorff_accurate.csv" Human_wk23_whole.off 0.4 "0 1 2" "  set Surface accuracy = 0.02"; fi
if want macaque; then hausdorff "$here/hausdorff_macaque.csv" MacaqueR_G85.ply 0.2 "0 1 2" "  set Surface accuracy = 0.05"; fi
for f in results.csv timing.csv hausdorff.csv hausdorff_half.csv hausdorff_accurate.csv hausdorff_macaque.csv; do
  [ ! -f "$here/$f" ] || cat "$here/$f"
done
