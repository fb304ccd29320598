#ifndef sulcus_surface_surface_mesh_h
#define sulcus_surface_surface_mesh_h

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * A triangle surface as it comes out of a file: vertex positions and
   * triangles as vertex indices (0-based). Polygons of the file are split
   * into triangle fans, so that everything downstream sees triangles only.
   * No topology is built here; morph::TriangleMesh does that and checks it.
   */
  struct SurfaceMesh
  {
    std::vector<dealii::Point<3>>            vertices;
    std::vector<std::array<unsigned int, 3>> triangles;
  };

  /**
   * Read a triangle surface, the format chosen by the file name's extension
   * (case-insensitive): .off, .ply (ASCII, binary little and big endian),
   * .stl (ASCII and binary), .obj, .vtk (legacy ASCII POLYDATA or
   * UNSTRUCTURED_GRID), .vtu (ASCII or base64 inline data, zlib-compressed
   * or not).
   *
   * Every defect the reader can see is an InputError with the file and the
   * line (ASCII formats) or the entity (binary formats): a missing or
   * unreadable file, an unknown extension, an empty surface, a truncated
   * file, a number that does not parse, a non-finite coordinate, a face that
   * names a vertex the file does not have, a face with fewer than three
   * vertices. Topological checks (non-manifold edges, components,
   * orientation) are not done here.
   */
  SurfaceMesh
  read_surface(const std::string &filename);
} // namespace sulcus

#endif
