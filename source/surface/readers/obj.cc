// The reader of Wavefront OBJ surfaces (v and f lines).

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      /**
       * The vertex of a face item "a", "a/b", "a//c" or "a/b/c", 0-based:
       * positive indices count from 1, negative ones back from the last
       * vertex read so far.
       */
      long long
      obj_vertex(const Tokenizer  &in,
                 const Token      &item,
                 const std::size_t face,
                 const std::size_t n_vertices)
      {
        long long  i      = 0;
        const auto result = std::from_chars(item.begin, item.end, i);
        if (result.ec != std::errc()
            || (result.ptr != item.end && *result.ptr != '/'))
          fail(in.file,
               item.line,
               "expected a vertex index such as 3, 3/1, 3//2 or 3/1/2, found "
                 + quoted(item));
        const std::string name = "face " + std::to_string(face);
        if (i == 0)
          fail(in.file,
               item.line,
               name + " refers to vertex 0, but OBJ indices start at 1");
        if (i > 0)
          return i - 1; // checked in MeshBuilder::finish(), may refer forward
        if (static_cast<long long>(n_vertices) + i < 0)
          fail(in.file,
               item.line,
               name + " refers to vertex " + std::to_string(i) + ", but only "
                 + std::to_string(n_vertices)
                 + " vertices are defined before it");
        return static_cast<long long>(n_vertices) + i;
      }
    } // namespace



    SurfaceMesh
    read_obj(const std::string &file, const std::string &text)
    {
      Tokenizer   in(file, text.data(), text.data() + text.size(), 1, true);
      MeshBuilder out(file, "face", 1);
      std::size_t face = 0;

      while (!in.at_end())
      {
        const Token key = in.next();
        if (key.is("v"))
        {
          const double x = in.number_on_line("a vertex coordinate");
          const double y = in.number_on_line("a vertex coordinate");
          const double z = in.number_on_line("a vertex coordinate");
          out.add_vertex(x, y, z, key.line);
        }
        else if (key.is("f"))
        {
          ++face;
          out.polygons.start(face, key.line);
          for (Token item = in.next_on_line(); !item.empty();
               item       = in.next_on_line())
            out.polygons.push(obj_vertex(in, item, face, out.n_vertices()));
        }
        // vn, vt, g, o, s, usemtl, mtllib, l, ... carry nothing we need.
        in.skip_line();
      }
      return out.finish();
    }
  } // namespace surface_readers
} // namespace sulcus
