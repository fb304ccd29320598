#include <sulcus/geometry/local_width.h>

namespace sulcus
{
  double
  local_width(const SurfaceDistance<3> &surface,
              const Point<3>           &x,
              const Tensor<1, 3>       &normal)
  {
    return x.distance(surface.closest_point(x, -normal));
  }
} // namespace sulcus
