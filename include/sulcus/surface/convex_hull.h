#ifndef sulcus_surface_convex_hull_h
#define sulcus_surface_convex_hull_h

#include <deal.II/base/point.h>

#include <array>
#include <vector>

namespace sulcus
{
  /**
   * The convex hull of a point cloud in 3D as triangles (CGAL's
   * convex_hull_3; for points in one plane, the 2D hull in that plane as a
   * fan, and nothing for collinear points). Used for the
   * gyrification index (surface area over hull area) of simulated and real
   * brains and for the sulcal depth (distance to the hull).
   */
  std::vector<std::array<dealii::Point<3>, 3>>
  convex_hull_triangles(const std::vector<dealii::Point<3>> &points);

  /** Total area of a list of triangles (such as a hull). */
  double
  area_of_triangles(const std::vector<std::array<dealii::Point<3>, 3>> &t);

  /** Area of the convex hull of @p points. */
  double
  convex_hull_area(const std::vector<dealii::Point<3>> &points);

  /**
   * Distance from each of @p queries to the boundary of the convex hull
   * given by @p hull (from convex_hull_triangles), through an AABB tree, so
   * that a million queries take a fraction of a second.
   */
  /** The nearest points of the hull to some queries, and their faces. */
  struct HullProjection
  {
    std::vector<dealii::Point<3>> points;
    std::vector<unsigned int>     faces;
  };

  /**
   * The point of the hull @p hull (from convex_hull_triangles) nearest to
   * each of @p queries, and the hull triangle it lies on (AABB tree).
   */
  HullProjection
  project_onto_hull(const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                    const std::vector<dealii::Point<3>> &queries);

  std::vector<double>
  distance_to_hull(const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                   const std::vector<dealii::Point<3>>                &queries);
} // namespace sulcus

#endif
