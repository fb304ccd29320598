// The shared parts of the surface readers that are not inline in
// reader_tools.h: errors, the colder members of Tokenizer and MeshBuilder
// (fan splitting and the index check), and the VTK cell arrays.

#include <sulcus/base/input_error.h>

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      constexpr long long vtk_triangle = 5;
      constexpr long long vtk_polygon  = 7;
      constexpr long long vtk_tetra    = 10;
      constexpr long long vtk_quad     = 9;
    } // namespace



    [[noreturn]] void
    fail(const std::string &file,
         const unsigned int line,
         const std::string &message)
    {
      throw InputError(file, line, message);
    }



    std::string
    to_lower(std::string s)
    {
      for (char &c : s)
        c = to_lower(c);
      return s;
    }



    std::string
    quoted(const Token &t)
    {
      const std::size_t n = t.end - t.begin;
      return "'" + std::string(t.begin, std::min<std::size_t>(n, 40))
             + (n > 40 ? "...'" : "'");
    }



    void
    Tokenizer::skip_block()
    {
      skip_line();
      while (p < end)
      {
        const char *q = p;
        while (q < end && is_blank(*q))
          ++q;
        if (q >= end || *q == '\n')
        {
          p = q;
          skip_line();
          return;
        }
        skip_line();
      }
    }



    void
    Tokenizer::missing(const Token &t, const char *what) const
    {
      if (p >= end)
        throw Truncated{current_line};
      fail(file,
           t.line,
           std::string("expected ") + what + ", found end of line");
    }



    bool
    host_is_little_endian()
    {
      const std::uint16_t one = 1;
      unsigned char       first_byte;
      std::memcpy(&first_byte, &one, 1);
      return first_byte == 1;
    }



    void
    MeshBuilder::reserve(const std::size_t n_vertices,
                         const std::size_t n_polygons,
                         const std::size_t file_size)
    {
      mesh.vertices.reserve(std::min(n_vertices, file_size / 3));
      const std::size_t n = std::min(n_polygons, file_size / 4);
      polygons.starts.reserve(n);
      polygons.numbers.reserve(n);
      polygons.lines.reserve(n);
      polygons.indices.reserve(3 * n);
    }



    TetMesh
    MeshBuilder::finish_tetrahedra()
    {
      if (mesh.vertices.empty())
        fail(file, 0, "no vertices");
      if (polygons.size() == 0)
        fail(file, 0, "no tetrahedra");
      TetMesh result;
      result.vertices = std::move(mesh.vertices);
      result.tetrahedra.reserve(polygons.size());
      for (std::size_t k = 0; k < polygons.size(); ++k)
      {
        const std::size_t begin = polygons.starts[k];
        const std::size_t end   = k + 1 < polygons.size()
                                    ? polygons.starts[k + 1]
                                    : polygons.indices.size();
        if (end - begin != 4)
          fail(file,
               polygons.lines[k],
               polygon_name(k) + " has " + std::to_string(end - begin)
                 + " vertices; a tetrahedron has 4");
        std::array<unsigned int, 4> t;
        for (std::size_t i = 0; i < 4; ++i)
        {
          const long long v = polygons.indices[begin + i];
          if (v < 0 || static_cast<std::size_t>(v) >= result.vertices.size())
            fail(file,
                 polygons.lines[k],
                 polygon_name(k) + " refers to vertex "
                   + std::to_string(v + index_base) + ", but the file has "
                   + std::to_string(result.vertices.size())
                   + " vertices (indices start at " + std::to_string(index_base)
                   + ")");
          t[i] = static_cast<unsigned int>(v);
        }
        result.tetrahedra.push_back(t);
      }
      return result;
    }



    SurfaceMesh
    MeshBuilder::finish()
    {
      if (mesh.vertices.empty())
        fail(file, 0, "no vertices");
      if (polygons.size() == 0)
        fail(file, 0, "no faces");

      const std::size_t n_vertices = mesh.vertices.size();
      // n - 2 triangles per polygon; polygons with n < 3 fail below.
      if (polygons.indices.size() > 2 * polygons.size())
        mesh.triangles.reserve(polygons.indices.size() - 2 * polygons.size());
      for (std::size_t k = 0; k < polygons.size(); ++k)
      {
        const std::size_t begin = polygons.starts[k];
        const std::size_t end   = k + 1 < polygons.size()
                                    ? polygons.starts[k + 1]
                                    : polygons.indices.size();
        const long long  *v     = polygons.indices.data() + begin;
        const std::size_t n     = end - begin;
        if (n < 3)
          fail(file,
               polygons.lines[k],
               polygon_name(k) + " has " + std::to_string(n)
                 + " vertices; a face needs at least 3");
        for (std::size_t i = 0; i < n; ++i)
          if (v[i] < 0 || static_cast<std::size_t>(v[i]) >= n_vertices)
            fail(file,
                 polygons.lines[k],
                 polygon_name(k) + " refers to vertex "
                   + std::to_string(v[i] + index_base) + ", but the file has "
                   + std::to_string(n_vertices) + " vertices (indices start at "
                   + std::to_string(index_base) + ")");
        for (std::size_t i = 1; i + 1 < n; ++i)
          mesh.triangles.push_back({{static_cast<unsigned int>(v[0]),
                                     static_cast<unsigned int>(v[i]),
                                     static_cast<unsigned int>(v[i + 1])}});
      }
      return std::move(mesh);
    }



    std::string
    MeshBuilder::polygon_name(const std::size_t k) const
    {
      return std::string(face_name) + " " + std::to_string(polygons.numbers[k]);
    }



    void
    check_offsets(const std::string &file,
                  const unsigned int line,
                  const CellArrays  &c)
    {
      if (c.offsets.empty() || c.offsets[0] != 0)
        fail(file, line, "cell offsets must start at 0");
      for (std::size_t k = 1; k < c.offsets.size(); ++k)
        if (c.offsets[k] < c.offsets[k - 1]
            || static_cast<std::size_t>(c.offsets[k]) > c.connectivity.size())
          fail(file,
               line,
               "cell offsets are corrupt: offset " + std::to_string(k) + " is "
                 + std::to_string(c.offsets[k]) + " (after "
                 + std::to_string(c.offsets[k - 1]) + ", with "
                 + std::to_string(c.connectivity.size())
                 + " connectivity entries)");
    }



    void
    add_cells(MeshBuilder                  &out,
              const CellArrays             &c,
              const std::vector<long long> *types)
    {
      for (std::size_t k = 0; k < c.n_cells(); ++k)
      {
        const long long    type = types ? (*types)[k] : vtk_polygon;
        const long long    n    = c.offsets[k + 1] - c.offsets[k];
        const unsigned int line = c.lines.empty() ? 0 : c.lines[k];
        if ((type == vtk_triangle && n != 3) || (type == vtk_quad && n != 4))
          fail(out.file,
               line,
               "cell " + std::to_string(k) + " has type " + std::to_string(type)
                 + (type == vtk_triangle ? " (triangle)" : " (quad)") + " but "
                 + std::to_string(n) + " points");
        if (type != vtk_triangle && type != vtk_polygon && type != vtk_quad)
          continue;
        out.polygons.start(k, line);
        for (long long j = c.offsets[k]; j < c.offsets[k + 1]; ++j)
          out.polygons.push(c.connectivity[j]);
      }
      if (c.n_cells() > 0 && out.polygons.size() == 0)
        fail(
          out.file,
          0,
          "no faces: none of the " + std::to_string(c.n_cells())
            + " cells is a triangle, polygon or quad (VTK cell types 5, 7, 9)");
    }



    void
    add_tetrahedra(MeshBuilder                  &out,
                   const CellArrays             &c,
                   const std::vector<long long> &types)
    {
      for (std::size_t k = 0; k < c.n_cells(); ++k)
        if (types[k] == vtk_tetra)
        {
          out.polygons.start(k, c.lines.empty() ? 0 : c.lines[k]);
          for (long long i = c.offsets[k]; i < c.offsets[k + 1]; ++i)
            out.polygons.push(c.connectivity[i]);
        }
    }



    bool
    has_tetrahedra(const std::vector<long long> &types)
    {
      return std::find(types.begin(), types.end(), vtk_tetra) != types.end();
    }
  } // namespace surface_readers
} // namespace sulcus
