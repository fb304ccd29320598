#ifndef sulcus_geometry_local_width_h
#define sulcus_geometry_local_width_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <sulcus/geometry/surface_distance.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * How wide a closed surface is at its point @p x of outward normal
   * @p normal: the distance to the nearest part of it that faces the other
   * way (an outward normal with a negative component along @p normal):
   * the other wall of a slot (the interhemispheric fissure, two lobes that
   * nearly touch) or the other side of a thin part. On a sphere of radius
   * R that is √2 R (the nearest such point is on the equator of @p x); on
   * a flat face next to a sharp edge the faces across the edge do not
   * count unless they turn by more than a right angle. Surface cells much
   * wider than a slot cannot follow its floor: the quadrilaterals across
   * it fold onto each other.
   */
  double
  local_width(const SurfaceDistance<3> &surface,
              const Point<3>           &x,
              const Tensor<1, 3>       &normal);
} // namespace sulcus

#endif
