#ifndef sulcus_output_deformed_surface_h
#define sulcus_output_deformed_surface_h

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <set>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * The deformed outer boundary as a polyline (2D) or quadrilateral mesh
   * (3D) of the cell corners, gathered on rank 0. Vertices are identified
   * across ranks by the global index of their first displacement DoF, so
   * the result does not depend on the partition.
   */
  template <int dim>
  struct DeformedSurface
  {
    std::vector<Point<dim>> points;
    /** The first DoF of each point's vertex (identifies it across ranks). */
    std::vector<types::global_dof_index> keys;
    /** Segments (2D, 2 indices) or quadrilaterals (3D, 4 indices). */
    std::vector<std::array<unsigned int, (dim == 2 ? 2 : 4)>> faces;

    /**
     * Collect the faces with an id in @p ids of the locally owned cells,
     * displaced by @p ghosted_u, on rank 0 (empty elsewhere).
     */
    void
    gather(const DoFHandler<dim>               &dof_handler,
           const TrilinosWrappers::MPI::Vector &ghosted_u,
           const std::set<types::boundary_id>  &ids);

    /**
     * The faces as segments (2D) or triangles (3D, each quadrilateral
     * split in two as for measure()), for a SurfaceDistance.
     */
    std::vector<std::array<Point<dim>, dim>>
    simplices() const;

    /** Perimeter (2D) or area (3D, quads split in two triangles). */
    double
    measure() const;

    /** Perimeter or area of the convex hull of the points. */
    double
    convex_hull_measure() const;

    /**
     * The same for the points together with their mirror images in the
     * plane x_axis = position: the hull of a whole brain of which this is
     * the outer surface of one half.
     */
    double
    mirrored_convex_hull_measure(unsigned int axis, double position) const;

    /**
     * Number of pairs of faces that touch or cross without sharing a
     * vertex: the outer surface has come into self-contact.
     */
    unsigned int
    count_self_intersections() const;

    /** Scalar fields at the points, by name, for write(). */
    using Fields = std::vector<std::pair<std::string, std::vector<double>>>;

    /**
     * Write as VTU polyline (2D) or PLY triangles (3D), with the scalar
     * point @p fields.
     */
    void
    write(const std::string &filename, const Fields &fields = Fields()) const;

    /** 2D: draw the outline with gnuplot into a PNG; false if no gnuplot. */
    bool
    write_png(const std::string &filename, const std::string &title) const;
  };
} // namespace sulcus

#endif
