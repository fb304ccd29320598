#ifndef sulcus_geometry_tet_mesh_h
#define sulcus_geometry_tet_mesh_h

#include <deal.II/base/point.h>
#include <deal.II/grid/tria_description.h>

#include <sulcus/surface/volume_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /** Six times the signed volume of tetrahedron @p t of @p mesh. */
  double
  signed_volume_6(const TetMesh &mesh, const std::array<unsigned int, 4> &t);

  /** Total volume of the mesh (after orientation: positive). */
  double
  volume(const TetMesh &mesh);

  /**
   * Give every tetrahedron positive volume. Files use either orientation
   * convention, so a mesh whose tetrahedra are all negative is flipped as a
   * whole (and the return value says so); a mesh with both signs is
   * tangled and refused, as is a tetrahedron of (relatively) zero volume or
   * one naming a vertex that does not exist: an InputError naming @p source
   * and the tetrahedron (1-based, as a user counts them in the file).
   * Returns true if the tetrahedra were flipped.
   */
  bool
  orient_tetrahedra(TetMesh &mesh, const std::string &source);

  /**
   * Remove the tetrahedra that make the mesh a non-manifold: at every vertex
   * and every edge, the tetrahedra around it must be connected through
   * faces that contain it; where they form several groups (two parts of a
   * thin region touching only along an edge or at a vertex), all but the
   * largest group are removed, repeated until none is left, and unused
   * vertices dropped. p4est's 2:1 balance aborts on such pinched
   * connections, and they are not physical (a fold of tissue touching
   * itself). Returns the number of tetrahedra removed.
   */
  unsigned int
  remove_pinched_tetrahedra(TetMesh &mesh);

  /**
   * Remove the tetrahedra with two or more faces on the boundary (one
   * pass: a region one tetrahedron thick loses its outer tetrahedra once,
   * not all of them). Their hexahedra have six of eight vertices on the
   * surface, which cortex layers would have to push inwards along two
   * directions at once (see insert_cortex_layers()); without them the
   * boundary is cut across the ridge the tetrahedron capped, and the snap
   * of later refinements brings it back towards the input surface.
   * Returns the number removed and their volume.
   */
  std::pair<unsigned int, double>
  remove_boundary_caps(TetMesh &mesh);

  /**
   * Split each tetrahedron into four hexahedra through its edge midpoints,
   * face centroids and centroid, one hexahedron per corner. Shared edges
   * and faces get one midpoint, so the hexahedra are conforming. The cells
   * are in deal.II's lexicographic vertex order with positive Jacobian for
   * positively oriented tetrahedra; material and manifold ids are left at
   * their defaults. The split keeps the volume exactly (the hexahedra's
   * faces are planar quadrilaterals).
   */
  void
  split_into_hexahedra(const TetMesh            &mesh,
                       std::vector<Point<3>>    &vertices,
                       std::vector<CellData<3>> &cells);

  /** Which of the @p n_vertices lie on a face of only one of the hexahedra. */
  std::vector<char>
  boundary_vertices(const std::vector<CellData<3>> &cells,
                    unsigned int                    n_vertices);

  /** The hexahedra around each vertex. */
  std::vector<std::vector<unsigned int>>
  cells_at_vertices(const std::vector<CellData<3>> &cells,
                    unsigned int                    n_vertices);

  /**
   * The smallest scaled Jacobian (see MeshQuality) of the hexahedra
   * @p around, which index @p cells.
   */
  double
  worst_scaled_jacobian(const std::vector<unsigned int> &around,
                        const std::vector<CellData<3>>  &cells,
                        const std::vector<Point<3>>     &vertices);

  /**
   * Smooth the interior vertices of a hexahedral mesh: each moves to the
   * mean of its edge neighbours if that raises the smallest scaled Jacobian
   * of the cells around it (Gauss-Seidel, @p passes sweeps). The split of
   * tetrahedra leaves flat hexahedra under the surface wherever a
   * tetrahedron was flat; projecting refined boundary points onto a curved
   * surface would invert them. Returns the smallest scaled Jacobian after.
   */
  double
  smooth_hexahedra(std::vector<Point<3>>          &vertices,
                   const std::vector<CellData<3>> &cells,
                   unsigned int                    passes);
} // namespace sulcus

#endif
