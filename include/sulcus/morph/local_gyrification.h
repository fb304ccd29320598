#ifndef sulcus_morph_local_gyrification_h
#define sulcus_morph_local_gyrification_h

#include <deal.II/base/point.h>

#include <sulcus/surface/triangle_mesh.h>

#include <array>
#include <vector>

namespace sulcus
{
  /**
   * The local gyrification index (after Schaer et al. 2008): how much
   * surface is folded under each part of its outer hull. Every surface
   * triangle is assigned to the point of the convex hull nearest to its
   * centroid; at a point p of the hull
   *
   *   LGI(p) = Σ_t w(|p_t − p|) A_t / Σ_g w(|c_g − p|) B_g,
   *
   * with A_t the surface triangles' areas at their hull points p_t and
   * B_g the hull's area, both gathered in cells of width r/8 (at each
   * cell's centre of area c_g), and the smooth kernel w(d) = (1 − d²/r²)²
   * of support r,
   * which replaces Schaer's sharp sphere so that the index does not jump
   * as triangles cross its rim. A vertex takes the value at the cell of
   * its nearest hull point. Schaer closes the surface
   * morphologically (a 15 mm sphere) where this uses the convex hull;
   * on a brain the two differ in the interhemispheric fissure and the
   * deep notches, not on the lateral surface.
   *
   * Invariants: LGI = 1 on a convex surface; as r grows past the surface's
   * size every LGI tends to the global gyrification index (area over hull
   * area).
   */
  struct LocalGyrification
  {
    double              radius = 0;
    std::vector<double> vertex;
    /** Wall time of the projections and of the sums. */
    double seconds = 0;
  };

  LocalGyrification
  local_gyrification(const TriangleMesh                                 &mesh,
                     const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                     double radius);
} // namespace sulcus

#endif
