// read_surface(): read the file and hand it to the reader of the format its
// extension names. The readers are in mesh_readers/.

#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/volume_mesh.h>

#include "readers/reader_tools.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <utility>

namespace sulcus
{
  using surface_readers::fail;
  using surface_readers::to_lower;
  using surface_readers::Truncated;

  namespace
  {
    std::string
    read_whole_file(const std::string &filename)
    {
      const std::unique_ptr<std::FILE, int (*)(std::FILE *)> f(
        std::fopen(filename.c_str(), "rb"), &std::fclose);
      if (!f)
        fail(filename, 0, "cannot open file");

      // Read in one go into a buffer of the file's size (growing a string
      // for a large file costs more than parsing it); then read on in case
      // the size was not known or the file grew.
      std::error_code   error;
      const std::size_t size = std::filesystem::is_regular_file(filename, error)
                                 ? static_cast<std::size_t>(
                                   std::filesystem::file_size(filename, error))
                                 : 0;
      std::string       text(error ? 0 : size, '\0');
      text.resize(std::fread(&text[0], 1, text.size(), f.get()));
      char        buffer[1 << 16];
      std::size_t n;
      while ((n = std::fread(buffer, 1, sizeof(buffer), f.get())) > 0)
        text.append(buffer, n);
      if (std::ferror(f.get()))
        fail(filename, 0, "cannot read file");
      return text;
    }



    /** The extension of @p filename in lower case, with its dot; empty if none.
     */
    std::string
    extension(const std::string &filename)
    {
      const std::size_t slash = filename.find_last_of('/');
      const std::size_t dot   = filename.find_last_of('.');
      if (dot == std::string::npos
          || (slash != std::string::npos && dot < slash))
        return "";
      return to_lower(filename.substr(dot));
    }

    /**
     * Read @p filename whole and hand it to @p reader; raise the errors
     * every format shares: an unreadable or empty file, one that ends early.
     */
    template <typename Reader>
    auto
    read_checked(const std::string &filename, Reader reader)
    {
      const std::string text = read_whole_file(filename);
      if (text.empty())
        fail(filename, 0, "the file is empty");
      try
      {
        return reader(filename, text);
      }
      catch (const Truncated &t)
      {
        fail(filename, t.line, "unexpected end of file");
      }
    }



    /**
     * Read @p filename with the reader its extension picks from @p readers;
     * @p kind ("surface", "volume mesh") names the format in messages. The
     * errors every format shares are raised here: no or an unknown
     * extension, an unreadable or empty file, a file that ends early.
     */
    template <typename Mesh, std::size_t N>
    Mesh
    read_by_extension(
      const std::string &filename,
      const std::pair<const char *,
                      Mesh (*)(const std::string &, const std::string &)> (
        &readers)[N],
      const std::string &kind)
    {
      const std::string ext = extension(filename);
      Mesh (*reader)(const std::string &, const std::string &) = nullptr;
      std::string known;
      for (const auto &r : readers)
      {
        known += std::string(known.empty() ? "" : " ") + r.first;
        if (ext == r.first)
          reader = r.second;
      }
      if (reader == nullptr)
        fail(filename,
             0,
             (ext.empty() ? "the file name has no extension, so the " + kind
                              + " format is unknown"
                          : "unknown " + kind + " format '" + ext + "'")
               + " (known: " + known + ")");

      return read_checked(filename, reader);
    }



    /** Whether @p filename begins with the FreeSurfer triangle magic. */
    bool
    has_freesurfer_magic(const std::string &filename)
    {
      const std::unique_ptr<std::FILE, int (*)(std::FILE *)> f(
        std::fopen(filename.c_str(), "rb"), &std::fclose);
      if (!f)
        return false; // the reader by extension will say so
      std::string head(3, '\0');
      head.resize(std::fread(&head[0], 1, head.size(), f.get()));
      return surface_readers::is_freesurfer_surface(head);
    }



    /** A GIfTI file that must hold a surface. */
    SurfaceMesh
    read_gifti_surface(const std::string &file, const std::string &text)
    {
      surface_readers::GiftiContent content
        = surface_readers::read_gifti(file, text);
      if (content.surface.vertices.empty())
        fail(file,
             0,
             "the file has no surface (no NIFTI_INTENT_POINTSET and "
             "NIFTI_INTENT_TRIANGLE DataArrays): per-vertex data files "
             "(.shape.gii, .func.gii) go with a surface, not instead of it");
      return std::move(content.surface);
    }



    /** lh.sulc: "sulc"; out.SI.curv: "SI"; thickness: "thickness". */
    std::string
    curv_field_name(const std::string &filename)
    {
      std::string name = filename.substr(filename.find_last_of('/') + 1);
      if (extension(name) == ".curv" && name.size() > 5)
        name.resize(name.size() - 5);
      const std::size_t dot = name.find_last_of('.');
      return dot == std::string::npos || dot + 1 == name.size()
               ? name
               : name.substr(dot + 1);
    }
  } // namespace



  SurfaceMesh
  read_surface(const std::string &filename)
  {
    // FreeSurfer names its surfaces lh.pial, rh.white, ...: the magic
    // number, not the name, says what they are.
    if (has_freesurfer_magic(filename))
      return read_checked(filename, &surface_readers::read_freesurfer_surface);
    using Reader = SurfaceMesh (*)(const std::string &, const std::string &);
    static const std::pair<const char *, Reader> readers[]
      = {{".off", &surface_readers::read_off},
         {".ply", &surface_readers::read_ply},
         {".stl", &surface_readers::read_stl},
         {".obj", &surface_readers::read_obj},
         {".vtk", &surface_readers::read_vtk},
         {".vtu", &surface_readers::read_vtu},
         {".gii", &read_gifti_surface},
         // Without the magic number: read_freesurfer_surface() says so.
         {".pial", &surface_readers::read_freesurfer_surface},
         {".white", &surface_readers::read_freesurfer_surface},
         {".inflated", &surface_readers::read_freesurfer_surface},
         {".sphere", &surface_readers::read_freesurfer_surface},
         {".orig", &surface_readers::read_freesurfer_surface},
         {".smoothwm", &surface_readers::read_freesurfer_surface}};
    return read_by_extension(filename, readers, "surface");
  }



  VertexScalars
  read_vertex_data(const std::string &filename)
  {
    if (extension(filename) == ".gii")
    {
      surface_readers::GiftiContent content
        = read_checked(filename, &surface_readers::read_gifti);
      if (content.fields.empty())
        fail(filename,
             0,
             "the file has no per-vertex data (only a point set and "
             "triangles)");
      return std::move(content.fields);
    }
    std::vector<double> values
      = read_checked(filename, &surface_readers::read_freesurfer_curv);
    return {{curv_field_name(filename), std::move(values)}};
  }



  bool
  is_tet_mesh_file(const std::string &filename)
  {
    const std::string ext = extension(filename);
    if (ext == ".msh" || ext == ".mesh" || ext == ".neu")
      return true;
    if (ext != ".vtk" && ext != ".vtu")
      return false;
    try
    {
      surface_readers::MeshBuilder out(filename);
      surface_readers::CellArrays  cells;
      std::vector<long long>       types;
      const std::string            text         = read_whole_file(filename);
      bool                         unstructured = true;
      if (ext == ".vtk")
        surface_readers::read_vtk_grid(
          filename, text, out, cells, types, unstructured);
      else
        surface_readers::read_vtu_grid(filename, text, out, cells, types);
      return unstructured && surface_readers::has_tetrahedra(types);
    }
    catch (...)
    {
      return false; // read_surface() will say what is wrong
    }
  }



  TetMesh
  read_tet_mesh(const std::string &filename)
  {
    using Reader = TetMesh (*)(const std::string &, const std::string &);
    static const std::pair<const char *, Reader> readers[]
      = {{".msh", &surface_readers::read_msh},
         {".mesh", &surface_readers::read_medit_or_netgen},
         {".neu", &surface_readers::read_medit_or_netgen},
         {".vtk", &surface_readers::read_vtk_tets},
         {".vtu", &surface_readers::read_vtu_tets}};
    return read_by_extension(filename, readers, "volume mesh");
  }
} // namespace sulcus
