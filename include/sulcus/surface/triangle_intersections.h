#ifndef sulcus_surface_triangle_intersections_h
#define sulcus_surface_triangle_intersections_h

#include <deal.II/base/point.h>

#include <array>
#include <utility>
#include <vector>

namespace sulcus
{
  /**
   * Pairs of triangles that touch or cross without sharing a vertex (CGAL's
   * box intersection to find candidate pairs, then an exact-predicate
   * triangle test): a self-intersecting surface, or a deformed surface in
   * self-contact. Pairs are (smaller index, larger index), sorted. Triangles
   * that share a vertex are never reported, so a fold that passes through a
   * neighbouring triangle is not seen; for surfaces from MRI and from our
   * meshes, where crossings span many triangles, that costs nothing.
   */
  std::vector<std::pair<unsigned int, unsigned int>>
  intersecting_triangle_pairs(
    const std::vector<dealii::Point<3>>            &points,
    const std::vector<std::array<unsigned int, 3>> &triangles);

  /**
   * Twice the signed area of the triangle a, b, c: positive when it turns
   * counter-clockwise.
   */
  double
  orientation(const dealii::Point<2> &a,
              const dealii::Point<2> &b,
              const dealii::Point<2> &c);

  /**
   * Do the closed segments [a, b] and [c, d] meet (touch or cross)? The
   * orientation test of the plane, exact up to rounding of its products.
   */
  bool
  segments_meet(const dealii::Point<2> &a,
                const dealii::Point<2> &b,
                const dealii::Point<2> &c,
                const dealii::Point<2> &d);

  /**
   * Do the closed triangles @p t and @p s meet? (CGAL, exact predicates.)
   * Callers with many pairs screen them by their bounding boxes first:
   * a coplanar pair always takes CGAL's exact arithmetic.
   */
  bool
  triangles_meet(const std::array<dealii::Point<3>, 3> &t,
                 const std::array<dealii::Point<3>, 3> &s);
} // namespace sulcus

#endif
