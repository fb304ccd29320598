// Internal to the mesh readers: collecting polygons, checking and fan
// splitting them, the cell arrays of legacy VTK and VTU.

#ifndef sulcus_surface_readers_mesh_builder_h
#define sulcus_surface_readers_mesh_builder_h

#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/volume_mesh.h>

#include "binary_scalars.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  namespace surface_readers
  {
    /* ================================================================== */
    /*  Collecting the surface                                             */
    /* ================================================================== */

    /**
     * Polygons as the file gives them, before the index check and the fan
     * split. All formats collect them first and check at the end, because
     * some (PLY, VTU) may give faces before vertices and OBJ may refer
     * forward.
     */
    struct Polygons
    {
      std::vector<long long>    indices;
      std::vector<std::size_t>  starts;
      std::vector<std::size_t>  numbers; ///< for messages: "face 17"
      std::vector<unsigned int> lines;   ///< for messages; 0 if binary

      void
      start(const std::size_t number, const unsigned int line)
      {
        starts.push_back(indices.size());
        numbers.push_back(number);
        lines.push_back(line);
      }

      void
      push(const long long index)
      {
        indices.push_back(index);
      }

      std::size_t
      size() const
      {
        return starts.size();
      }
    };



    /**
     * Vertices and polygons of one file, and what is needed to name them in
     * messages: the kind of face ("face", "facet", "cell") and where vertex
     * numbering starts (OBJ: 1).
     */
    class MeshBuilder
    {
    public:
      MeshBuilder(const std::string &file,
                  const char        *face_name  = "face",
                  const unsigned int index_base = 0)
          : file(file)
          , face_name(face_name)
          , index_base(index_base)
      {
      }

      void
      add_vertex(const double       x,
                 const double       y,
                 const double       z,
                 const unsigned int line)
      {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
          fail(file,
               line,
               "vertex " + std::to_string(mesh.vertices.size() + index_base)
                 + " has a non-finite coordinate");
        mesh.vertices.emplace_back(x, y, z);
      }

      std::size_t
      n_vertices() const
      {
        return mesh.vertices.size();
      }

      /**
       * Reserve for the counts a header announces, but never more than the
       * @p file_size bytes could hold, so that a corrupt count cannot make
       * us allocate gigabytes before the file turns out to be short.
       */
      void
      reserve(const std::size_t n_vertices,
              const std::size_t n_polygons,
              const std::size_t file_size);

      /**
       * Check the polygons against the vertices, split them into triangle
       * fans (i0, ik, ik+1) and hand out the surface.
       */
      SurfaceMesh
      finish();

      /**
       * The same for a volume mesh whose polygons are tetrahedra: each must
       * have four vertices that exist.
       */
      TetMesh
      finish_tetrahedra();

      const std::string &file;
      const char        *face_name;
      Polygons           polygons;

    private:
      std::string
      polygon_name(const std::size_t k) const;

      unsigned int index_base;
      SurfaceMesh  mesh;
    };



    /* ================================================================== */
    /*  VTK cells (legacy and XML)                                         */
    /* ================================================================== */

    /** Cells as offsets into a connectivity array, the way VTK stores them. */
    struct CellArrays
    {
      std::vector<long long>    offsets{0}; ///< n_cells + 1, the first is 0
      std::vector<long long>    connectivity;
      std::vector<unsigned int> lines; ///< per cell; empty if unknown

      std::size_t
      n_cells() const
      {
        return offsets.size() - 1;
      }
    };



    void
    check_offsets(const std::string &file,
                  const unsigned int line,
                  const CellArrays  &c);



    /**
     * Add the triangles (5), polygons (7) and quads (9) of @p c; other cell
     * types (vertices, lines, volumes) are not part of a surface. Without
     * @p types, all cells are polygons.
     */
    void
    add_cells(MeshBuilder                  &out,
              const CellArrays             &c,
              const std::vector<long long> *types);



    /**
     * Add the tetrahedra (VTK type 10) of @p c; finish_tetrahedra() checks
     * that each has four vertices that exist.
     */
    void
    add_tetrahedra(MeshBuilder                  &out,
                   const CellArrays             &c,
                   const std::vector<long long> &types);



    /** Whether VTK cell @p types include a tetrahedron. */
    bool
    has_tetrahedra(const std::vector<long long> &types);
  } // namespace surface_readers
} // namespace sulcus

#endif
