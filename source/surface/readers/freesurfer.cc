// The readers of FreeSurfer's binary triangle surfaces (lh.pial, lh.white,
// ...) and of its per-vertex "curv" files (lh.curv, lh.sulc, lh.thickness,
// ...). Both are big-endian and begin with a three-byte magic number.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      /** The three-byte magic number at the start of @p text (-1 if short). */
      long
      magic(const std::string &text)
      {
        if (text.size() < 3)
          return -1;
        const auto byte = [&](const std::size_t i)
        { return static_cast<long>(static_cast<unsigned char>(text[i])); };
        return (byte(0) << 16) | (byte(1) << 8) | byte(2);
      }

      constexpr long triangle_magic = 0xFFFFFE;
      constexpr long quad_magic     = 0xFFFFFF;
      constexpr long new_quad_magic = 0xFFFFFD;
      constexpr long curv_magic     = 0xFFFFFF;

      /** A count stored as a big-endian int32; negative is an error. */
      std::size_t
      count(const std::string &file, BinaryReader &in, const char *what)
      {
        const long long n = in.value<long long>(Scalar::int32, what);
        if (n < 0)
          fail(file,
               0,
               std::string("the ") + what + " is negative (" + std::to_string(n)
                 + ")");
        return static_cast<std::size_t>(n);
      }
    } // namespace



    bool
    is_freesurfer_surface(const std::string &text)
    {
      return magic(text) == triangle_magic;
    }



    SurfaceMesh
    read_freesurfer_surface(const std::string &file, const std::string &text)
    {
      const long m = magic(text);
      if (m == quad_magic || m == new_quad_magic)
        fail(file,
             0,
             "a FreeSurfer quadrilateral surface is not supported; convert "
             "it to triangles (mris_convert)");
      if (m != triangle_magic)
        fail(file,
             0,
             "not a FreeSurfer triangle surface: it does not begin with the "
             "magic number 0xFFFFFE");
      // The creation stamp: text up to an empty line ("...\n\n").
      const std::size_t stamp_end = text.find("\n\n", 3);
      if (stamp_end == std::string::npos)
        fail(file,
             0,
             "the creation line after the magic number does not end with two "
             "newlines");
      const bool   swap = host_is_little_endian();
      BinaryReader in(text.data() + stamp_end + 2,
                      text.data() + text.size(),
                      swap);
      MeshBuilder  out(file);
      std::size_t  n_vertices = 0, n_faces = 0;
      try
      {
        n_vertices = count(file, in, "number of vertices");
        n_faces    = count(file, in, "number of faces");
      }
      catch (const Truncated &)
      {
        fail(file, 0, "unexpected end of file in the vertex and face counts");
      }
      out.reserve(n_vertices, n_faces, text.size());
      read_counted(file,
                   n_vertices,
                   "vertices",
                   [&](std::size_t)
                   {
                     const double x = in.value<double>(Scalar::float32, "");
                     const double y = in.value<double>(Scalar::float32, "");
                     const double z = in.value<double>(Scalar::float32, "");
                     out.add_vertex(x, y, z, 0);
                   });
      read_counted(file,
                   n_faces,
                   "faces",
                   [&](const std::size_t k)
                   {
                     out.polygons.start(k, 0);
                     for (unsigned int v = 0; v < 3; ++v)
                       out.polygons.push(
                         in.value<long long>(Scalar::int32, ""));
                   });
      // What follows (volume geometry tags) does not concern the surface.
      return out.finish();
    }



    std::vector<double>
    read_freesurfer_curv(const std::string &file, const std::string &text)
    {
      if (magic(text) != curv_magic)
        fail(file,
             0,
             "not a FreeSurfer curv file of the current format: it does not "
             "begin with the magic number 0xFFFFFF (old-format curv files "
             "are not supported; rewrite with mris_convert -c)");
      BinaryReader in(text.data() + 3,
                      text.data() + text.size(),
                      host_is_little_endian());
      std::size_t  n_vertices = 0;
      try
      {
        n_vertices = count(file, in, "number of vertices");
        count(file, in, "number of faces");
        const std::size_t per_vertex = count(file, in, "values per vertex");
        if (per_vertex != 1)
          fail(file,
               0,
               "has " + std::to_string(per_vertex)
                 + " values per vertex; a curv file has 1");
      }
      catch (const Truncated &)
      {
        fail(file, 0, "unexpected end of file in the header");
      }
      if (n_vertices > (text.size() - 15) / 4)
        fail(file,
             0,
             "unexpected end of file: the header gives "
               + std::to_string(n_vertices) + " vertices, the file holds "
               + std::to_string((text.size() - 15) / 4));
      std::vector<double> values(n_vertices);
      for (std::size_t i = 0; i < n_vertices; ++i)
      {
        values[i] = in.value<double>(Scalar::float32, "");
        if (!std::isfinite(values[i]))
          fail(file,
               0,
               "the value of vertex " + std::to_string(i) + " is not finite");
      }
      return values;
    }
  } // namespace surface_readers
} // namespace sulcus
