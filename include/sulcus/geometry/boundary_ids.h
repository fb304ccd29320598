#ifndef sulcus_geometry_boundary_ids_h
#define sulcus_geometry_boundary_ids_h

#include <deal.II/base/types.h>

namespace sulcus
{
  /** Boundary ids used by all scenes. */
  namespace BoundaryId
  {
    /** The outer (growing) surface: the brain's pial surface. */
    constexpr dealii::types::boundary_id outer = 0;
    /** The bottom of a layer-on-substrate block. */
    constexpr dealii::types::boundary_id bottom = 1;
    /** Lateral sides of a block: x-, x+, y-, y+ are 2, 3, 4, 5. */
    constexpr dealii::types::boundary_id side_first = 2;
    /** The cut face of a half brain: a symmetry (sliding) plane. */
    constexpr dealii::types::boundary_id symmetry = 6;
  } // namespace BoundaryId

  /** Material ids of the cells of an imported brain. */
  namespace MaterialId
  {
    /** Cells filled into the body (and every cell of a built-in scene). */
    constexpr dealii::types::material_id interior = 0;
    /** The layers of hexahedra through the cortex (see insert_cortex_layers()).
     */
    constexpr dealii::types::material_id cortex_layers = 1;
  } // namespace MaterialId
} // namespace sulcus

#endif
