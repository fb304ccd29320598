#ifndef sulcus_surface_volume_mesh_h
#define sulcus_surface_volume_mesh_h

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * A tetrahedral volume mesh: vertex positions and tetrahedra as four
   * vertex indices (0-based), positively oriented after orient_tetrahedra().
   * This is what the volume mesher produces and what the volume mesh
   * readers return; split_into_hexahedra() turns it into a coarse mesh that
   * p4est can refine with hanging nodes.
   */
  struct TetMesh
  {
    std::vector<Point<3>>                    vertices;
    std::vector<std::array<unsigned int, 4>> tetrahedra;
  };

  /**
   * Read a tetrahedral volume mesh: Gmsh .msh (2.2 or 4.1, ASCII or
   * binary), Medit .mesh, Netgen neutral (.mesh or .neu, told from Medit by
   * content), legacy ASCII VTK UNSTRUCTURED_GRID (.vtk) or VTU (.vtu, ASCII
   * or base64 inline data, compressed or not), their tetrahedra. Elements other
   * than tetrahedra are skipped. Defects are InputErrors with the file and
   * line, as for read_surface(); orientation is not checked here (see
   * orient_tetrahedra()).
   */
  TetMesh
  read_tet_mesh(const std::string &filename);

  /**
   * Whether @p filename is a volume mesh for read_tet_mesh(): by extension
   * (.msh, .mesh, .neu), or a .vtk or .vtu file with tetrahedra.
   */
  bool
  is_tet_mesh_file(const std::string &filename);
} // namespace sulcus

#endif
