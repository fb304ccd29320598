// Internal to the mesh readers, not part of the library's interface
// (hence here and not under include/): the entry point of each format, one
// per file of this folder, and what they share -- the error helpers and the
// tokenizer of the ASCII formats (tokenizer.h), endian-aware binary scalars
// (binary_scalars.h), collecting polygons and the cell arrays of VTK and VTU
// (mesh_builder.h).

#ifndef sulcus_surface_readers_reader_tools_h
#define sulcus_surface_readers_reader_tools_h

#include "binary_scalars.h"
#include "mesh_builder.h"
#include "tokenizer.h"

#include <string>

namespace sulcus
{
  namespace surface_readers
  {
    /* ================================================================== */
    /*  The formats, one file each                                         */
    /* ================================================================== */

    /**
     * Read the whole content @p text of @p file (the name is for messages).
     * Defects are an InputError, or Truncated if the input ends early, which
     * read_surface() reports as an unexpected end of file.
     */
    SurfaceMesh
    read_off(const std::string &file, const std::string &text);

    SurfaceMesh
    read_ply(const std::string &file, const std::string &text);

    SurfaceMesh
    read_stl(const std::string &file, const std::string &text);

    SurfaceMesh
    read_obj(const std::string &file, const std::string &text);

    SurfaceMesh
    read_vtk(const std::string &file, const std::string &text);

    SurfaceMesh
    read_vtu(const std::string &file, const std::string &text);

    /** Whether @p text begins with FreeSurfer's triangle-surface magic. */
    bool
    is_freesurfer_surface(const std::string &text);

    /** A FreeSurfer binary triangle surface (big-endian). */
    SurfaceMesh
    read_freesurfer_surface(const std::string &file, const std::string &text);

    /** The values of a FreeSurfer curv file (current format, 0xFFFFFF). */
    std::vector<double>
    read_freesurfer_curv(const std::string &file, const std::string &text);

    /** What a GIfTI file holds: a surface, per-vertex data, or both. */
    struct GiftiContent
    {
      /** Empty if the file has no point set and triangles. */
      SurfaceMesh                                              surface;
      std::vector<std::pair<std::string, std::vector<double>>> fields;
    };

    GiftiContent
    read_gifti(const std::string &file, const std::string &text);

    /**
     * The points, cells and cell types of a VTU file (ASCII, base64 or
     * zlib-compressed inline data), checked for consistency; read_vtu()
     * keeps the surface cells, read_vtu_tets() the tetrahedra.
     */
    void
    read_vtu_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &cells,
                  std::vector<long long> &types);

    /**
     * The points, cells and cell types of a legacy ASCII VTK file, checked
     * for consistency; read_vtk() keeps the surface cells, read_vtk_tets()
     * the tetrahedra (type 10).
     */
    void
    read_vtk_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &cells,
                  std::vector<long long> &types,
                  bool                   &unstructured);

    /* The volume mesh formats (gmsh.cc, medit_netgen.cc). */
    TetMesh
    read_msh(const std::string &file, const std::string &text);

    /** Medit (MeshVersionFormatted) or Netgen neutral, told by content. */
    TetMesh
    read_medit_or_netgen(const std::string &file, const std::string &text);

    TetMesh
    read_vtk_tets(const std::string &file, const std::string &text);

    TetMesh
    read_vtu_tets(const std::string &file, const std::string &text);
  } // namespace surface_readers
} // namespace sulcus

#endif
