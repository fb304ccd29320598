#ifndef sulcus_geometry_mesh_quality_h
#define sulcus_geometry_mesh_quality_h

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <ostream>
#include <set>

namespace sulcus
{
  using namespace dealii;

  /**
   * Quality of the active cells of a mesh, reduced over all MPI ranks:
   * what a user checks before trusting a run on an imported brain.
   *
   * The scaled Jacobian of a cell is the smallest, over its corners, of the
   * determinant of the three (2D: two) edge vectors leaving the corner
   * divided by the product of their lengths: 1 for a cube, 0 for a flat
   * corner, negative for an inverted cell. The aspect ratio is the longest
   * over the shortest edge. Near the surface, a cell with a face on the
   * outer surface has a tangential size (the face's diameter) and a depth
   * (cell measure over face measure), which says how many cells span the
   * cortical thickness.
   */
  struct MeshQuality
  {
    unsigned long long n_cells                = 0;
    unsigned long long n_surface_faces        = 0;
    double             min_scaled_jacobian    = 0.;
    double             max_scaled_jacobian    = 0.;
    double             max_aspect_ratio       = 0.;
    double             min_surface_face_size  = 0.;
    double             max_surface_face_size  = 0.;
    double             max_surface_cell_depth = 0.;
    /**
     * The summed measure of the active cells (area in 2D): for an imported
     * volume mesh it shows that the tetrahedron-to-hexahedron split and the
     * smoothing kept the volume of the tetrahedra.
     */
    double volume = 0.;
    /** The cell with the smallest scaled Jacobian, by its centre. */
    Point<3> worst_cell_centre;

    /**
     * Print one line per quantity, prefixed "mesh quality: ", and the
     * number of cells across the @p thickness at its worst.
     */
    void
    print(std::ostream &out, double thickness) const;
  };

  /**
   * The scaled Jacobian (see MeshQuality) of the quadrilateral or
   * hexahedron with these corners in deal.II's lexicographic order.
   */
  template <int dim>
  double
  scaled_jacobian(
    const std::array<Point<dim>, GeometryInfo<dim>::vertices_per_cell>
      &corners);

  template <int dim>
  MeshQuality
  compute_mesh_quality(const Triangulation<dim>           &tria,
                       const std::set<types::boundary_id> &outer_ids);
} // namespace sulcus

#endif
