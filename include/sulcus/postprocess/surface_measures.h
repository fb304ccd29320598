#ifndef sulcus_postprocess_surface_measures_h
#define sulcus_postprocess_surface_measures_h

#include <sulcus/output/deformed_surface.h>

namespace sulcus
{
  template <int dim>
  class Scene;

  /**
   * The gyrification index of the deformed outer surface: its measure over
   * that of its convex hull. A half brain is measured as the whole (twice
   * its surface over the hull of it and its mirror image); an open surface
   * (the top of a layer block) is traversed twice by the boundary of its
   * hull, so its flat state has GI = 1 only with a factor 2.
   */
  template <int dim>
  double
  gyrification_index(const DeformedSurface<dim> &surface,
                     const Scene<dim>           &scene);
} // namespace sulcus

#endif
