#ifndef sulcus_geometry_surface_distance_h
#define sulcus_geometry_surface_distance_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria_base.h>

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
   * every rank can answer for any point. Queries descend a bounding-volume
   * hierarchy of the faces (axis-aligned boxes, split at the median of the
   * longest axis), nearer child first, and skip every box farther than the
   * best exact distance found so far: the answer is the nearest point on the
   * faces (not the nearest vertex), and a point at depth D under faces of
   * size a examines about the D/a faces whose boxes are nearer than their
   * nearest point, each once. (An R-tree's k-nearest query asked again with
   * growing k examined each of them several times and sorted them: the
   * material points' distances took 4.5 to 6.7 times longer, half of a
   * short run on 0.75 M cells; doc/benchmarks.md.) Among equally near faces
   * the first given wins, so the answer does not depend on the hierarchy.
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
    /**
     * A box of the hierarchy: its bounds and either its two children
     * (`first` and `first + 1` in nodes) or, for a leaf, the faces
     * order[first, first + count).
     */
    struct Node
    {
      Point<dim>   lo, hi;
      unsigned int first = 0;
      unsigned int count = 0;
    };

    /** Build the hierarchy over order[begin, end) below node @p n. */
    void
    build(const unsigned int n,
          const unsigned int begin,
          const unsigned int end);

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
    std::vector<Node>                        nodes;
    std::vector<unsigned int>                order;
  };
} // namespace sulcus

#endif
