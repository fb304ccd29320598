#ifndef sulcus_geometry_surface_distance_h
#define sulcus_geometry_surface_distance_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria_base.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <array>
#include <set>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Exact distance from any point to the outer surface of a mesh: the
   * boundary faces with the given boundary ids, as segments (2D) or as two
   * triangles per quadrilateral (3D), gathered from all MPI ranks so that
   * every rank can answer for any point. Queries use an R-tree of the
   * faces' bounding boxes: the k nearest boxes are examined, k growing until
   * the farthest of them is farther than the best exact distance, so the
   * answer is the nearest point on the faces (not the nearest vertex) in
   * O(log n) typical time.
   */
  template <int dim>
  class SurfaceDistance
  {
  public:
    /**
     * Collect the boundary faces of @p tria with an id in @p ids, using the
     * vertex positions (the faces as the linear mapping sees them).
     */
    void
    reinit(const Triangulation<dim>           &tria,
           const std::set<types::boundary_id> &ids);

    /**
     * Use the given simplices (segments or triangles, oriented so that the
     * right-hand normal points outwards) as the surface.
     */
    void
    reinit(const std::vector<std::array<Point<dim>, dim>> &simplices);

    /** The point of the surface closest to @p p. */
    Point<dim>
    closest_point(const Point<dim> &p) const;

    /**
     * Distance from @p p to the surface. If @p direction is given, it
     * receives the unit vector from @p p towards the closest point, or the
     * outward face normal if @p p lies on the surface.
     */
    double
    distance(const Point<dim> &p, Tensor<1, dim> *direction = nullptr) const;

    /**
     * The closest point of the surface to @p p among the simplices whose
     * outward normal has a positive component along @p facing (the nearest
     * of all if there is none). On a thin sheet of tissue, both sides are
     * close; the facing condition keeps a point on the side it came from.
     */
    Point<dim>
    closest_point(const Point<dim> &p, const Tensor<1, dim> &facing) const;

    /** The outward normal of the simplex closest to @p p. */
    Tensor<1, dim>
    normal_near(const Point<dim> &p) const;

    /**
     * The index of the simplex closest to @p p (in the order given to
     * reinit(simplices)), its closest point in @p closest; for fields
     * given at the simplices' vertices.
     */
    std::size_t
    nearest_simplex(const Point<dim> &p, Point<dim> &closest) const;

    /** Number of simplices (segments or triangles) of the surface. */
    std::size_t
    n_simplices() const;

    /** The surface simplices, for output and tests. */
    const std::vector<std::array<Point<dim>, dim>> &
    simplices() const;

  private:
    using BoostPoint = boost::geometry::model::
      point<double, dim, boost::geometry::cs::cartesian>;
    using Box   = boost::geometry::model::box<BoostPoint>;
    using Value = std::pair<Box, unsigned int>;

    static BoostPoint
    to_boost(const Point<dim> &p);

    /**
     * The nearest simplex to @p p among those @p accept()s; returns its
     * index (or the size of faces() if none) and sets @p closest.
     */
    template <typename Predicate>
    std::size_t
    nearest(const Point<dim> &p,
            const Predicate  &accept,
            Point<dim>       &closest,
            double           &dist) const;

    std::vector<std::array<Point<dim>, dim>> faces;
    std::vector<Tensor<1, dim>>              outward_normals;
    boost::geometry::index::rtree<Value, boost::geometry::index::rstar<16>>
      tree;
  };
} // namespace sulcus

#endif
