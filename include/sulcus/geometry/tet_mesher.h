#ifndef sulcus_geometry_tet_mesher_h
#define sulcus_geometry_tet_mesher_h

#include <deal.II/base/point.h>

#include <sulcus/geometry/tet_mesh.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * Sizes of the tetrahedra that fill a closed surface. Near the surface,
   * where the cortex folds, the cells are small; they grow linearly with
   * the distance to the surface, beyond a band of fine cells, up to the
   * interior size.
   */
  struct TetMesherSizes
  {
    /** Target edge length of the tetrahedra at the surface. */
    double surface = 0.1;
    /** Largest edge length, reached deep inside. */
    double interior = 0.3;
    /** Width of the band under the surface that keeps the surface size. */
    double fine_band = 0.1;
    /** Growth of the size with distance beyond the band (size per depth). */
    double grading = 0.5;
    /**
     * Largest distance of a surface triangle's circumcentre from the input
     * surface, as a fraction of the surface size: how closely the remeshed
     * boundary follows the brain.
     */
    double surface_distance_fraction = 0.1;
    /** Mark edges between faces meeting at more than this angle (degrees)
     * as sharp features that the mesh keeps (for the cut face of a
     * hemisphere); 0 turns feature detection off.
     */
    double feature_angle = 0.;
  };

  /**
   * Mesh_3 gave up on a surface (one of its assertions failed: e.g. a
   * point it protects lies on the surface already, as where a cut plane
   * grazes a narrow slot). what() is CGAL's explanation; the caller knows
   * the file and turns it into an input error.
   */
  class MesherFailure : public std::runtime_error
  {
  public:
    explicit MesherFailure(const std::string &explanation)
        : std::runtime_error(explanation)
    {
    }
  };

  /**
   * Fill a closed, oriented, self-intersection free triangle surface with
   * graded tetrahedra (CGAL Mesh_3 on a polyhedral domain, followed by
   * sliver perturbation and exudation, which matter because each sliver
   * would become four flat hexahedra). The boundary of the result is a new
   * triangulation of the input surface, its vertices on the input
   * triangles. The result is deterministic (CGAL's default random seed).
   * Throws MesherFailure where Mesh_3 stops.
   */
  TetMesh
  tetrahedralise(const std::vector<Point<3>>                    &vertices,
                 const std::vector<std::array<unsigned int, 3>> &triangles,
                 const TetMesherSizes                           &sizes);

  /**
   * Cut the closed surface with the plane x_axis = position and keep the
   * part below (@p keep_below) or above it, closed by the planar cap
   * (CGAL's clip with volume clipping). Used to model one hemisphere.
   */
  void
  clip_closed_surface(std::vector<Point<3>>                    &vertices,
                      std::vector<std::array<unsigned int, 3>> &triangles,
                      unsigned int                              axis,
                      double                                    position,
                      bool                                      keep_below);
} // namespace sulcus

#endif
