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
} // namespace sulcus

#endif
