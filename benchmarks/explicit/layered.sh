#!/bin/sh
# The explicit ellipsoid on a cortex-resolving mesh: the surface of the
# ellipsoid of ellipsoid_3d_explicit.prm (semi-axes 1, 0.8, 0.6, h = 0.1 -
# 0.05 t, rate 1.9, contact on) sampled by `sulcus-morph sample ellipsoid
# --level 5` and imported with three cortex layers of 0.033 to a depth of
# 0.1 under a surface of SURFACE (tetrahedron edge; each surface triangle
# becomes three quadrilaterals), run on 2 ranks to t = END with `Mass
# scaling size` = each of SIZES (0: none), `Contact mass scaling` =
# CONTACT and `Mass scaling configuration` = CONFIG. Writes NAME.csv: per
# run and reported step (0.01 of t) the leapfrog steps, stable step, share
# of ω² from contact, GI, min J, penetration, the masses added by the
# mass scaling and by the contact mass scaling, the cut-backs and the wall
# time since the start, and NAME_summary.csv: per run cells, the share of
# cells scaled, added mass, the mesh time, the time stepping time,
# leapfrog steps and cut-backs. doc/benchmarks.md reads them: layered.csv
# is the default run to the onset (written before the columns scaled_mass,
# contact_mass and cutbacks were added), layered_contact.csv the run past
# it (`layered.sh BUILD 0.5 0.02 0.08 1 reference layered_contact`) and
# layered_contact_deformed.csv the same with the masses of the deformed
# cells (`... 1 deformed layered_contact_deformed`).
#
#   benchmarks/explicit/layered.sh [BUILD_DIR] [END] [SIZES] [SURFACE]
#                                  [CONTACT] [CONFIG] [NAME]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$(cd "$here/../.." && pwd)/build}
end=${2:-0.25}
sizes=${3:-"0 0.02"}
surface=${4:-0.08}
contact=${5:-0}
config=${6:-reference}
name=${7:-layered}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
. "$here/rows.sh"

"$build/sulcus-morph" sample ellipsoid --level 5 --out "$work/ellipsoid.off" > /dev/null
echo "mass_scaling_size,$explicit_rows_header" > "$here/$name.csv"
echo "mass_scaling_size,surface_cell_size,cells,scaled_cells,added_mass,stiffest_size,mesh_s,stepping_s,leapfrog_steps,cutbacks" \
  > "$here/${name}_summary.csv"
for a in $sizes; do
  cat > "$work/case.prm" <<PRM
set Dimension = 3
subsection Scene
  set Type = mesh
  subsection Mesh
    set File               = $work/ellipsoid.off
    set Surface cell size  = $surface
    set Interior cell size = 0.3
    set Fine band depth    = 0
    set Size grading       = 2
    subsection Cortex layers
      set Enable           = true
      set Number of layers = 3
      set Depth            = 0.1
    end
  end
end
subsection Mesh refinement
  set Global refinements = 0
  set Cortex refinements = 0
end
subsection Cortex
  set Thickness = 0.1 - 0.05*t
end
subsection Growth
  set Schedule                = rate
  set Gray matter growth rate = 1.9
end
subsection Time integration
  set Method   = explicit
  set End time = $end
  subsection Explicit
    set Density           = 0.01
    set Damping           = 10
    set Mass scaling size          = $a
    set Mass scaling configuration = $config
    set Contact mass scaling       = $contact
  end
end
subsection Output
  set Interval       = 0
  set Write solution = false
  set Write surface  = false
end
subsection Contact
  set Penalty factor = 100
end
PRM
  rm -rf "$work/out"
  # A run that stops (exit 3: cut-backs exhausted) is recorded up to there.
  mpirun -np 2 "$build/sulcus" --output-dir "$work/out" "$work/case.prm" \
    > "$work/log" 2>&1 || echo "sulcus stopped with exit code $?" >> "$work/log"
  explicit_rows "$a" "$work/log" "$work/out" >> "$here/$name.csv"
  cells=$(sed -n 's/^sulcus: mesh of \([0-9]*\) cells.*/\1/p; s/^sulcus: 3D, Q1, \([0-9]*\) cells.*/\1/p' "$work/log" | head -1)
  scaled=$(sed -n 's/.*raises the density of \([0-9.e+-]*\) % of the cells.*/\1/p' "$work/log" | head -1)
  added=$(sed -n 's/.* and adds \([0-9.e+-]*\) % to the mass.*/\1/p' "$work/log" | head -1)
  stiffest=$(sed -n 's/.*acts like a cube of \([0-9.e+-]*\)).*/\1/p' "$work/log" | head -1)
  echo "$a,$surface,$cells,${scaled:-0},${added:-0},${stiffest:-},$(explicit_totals "$work/log" "$work/out")" \
    | tee -a "$here/${name}_summary.csv"
done
