#ifndef sulcus_surface_surface_mesh_h
#define sulcus_surface_surface_mesh_h

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <utility>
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
   * or not), .gii (GIfTI: ASCII, base64 or gzipped base64 arrays), and
   * FreeSurfer binary triangle surfaces (lh.pial, lh.white, ...), which are
   * recognised by their magic number whatever the file is called.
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

  /** Named per-vertex scalars, in the vertex order of their surface. */
  using VertexScalars
    = std::vector<std::pair<std::string, std::vector<double>>>;

  /**
   * Read per-vertex data: a FreeSurfer curv file (lh.curv, lh.sulc,
   * lh.thickness, any name; told by its magic number), whose field is
   * named after the last dot-separated part of the file name before an
   * optional .curv (lh.sulc: "sulc"; out.SI.curv: "SI"), or a GIfTI file
   * (.gii, e.g. .shape.gii, .func.gii), one field per DataArray that is
   * neither a point set nor triangles, named by its "Name" metadata (else
   * its intent and number). Defects are InputErrors naming the file and
   * the line or entity, as for read_surface(); a file without per-vertex
   * data is one.
   */
  VertexScalars
  read_vertex_data(const std::string &filename);
} // namespace sulcus

#endif
