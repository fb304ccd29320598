// The reader of OFF (Object File Format) surfaces, ASCII only.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      /**
       * Header keywords whose extra per-vertex data (colours, normals,
       * texture coordinates) we skip; 4OFF and nOFF change the dimension and
       * are not accepted.
       */
      bool
      is_off_keyword(const Token &t)
      {
        for (const char *keyword : {"OFF",
                                    "COFF",
                                    "NOFF",
                                    "CNOFF",
                                    "STOFF",
                                    "STCOFF",
                                    "STNOFF",
                                    "STCNOFF"})
          if (t.is(keyword))
            return true;
        return false;
      }
    } // namespace



    SurfaceMesh
    read_off(const std::string &file, const std::string &text)
    {
      Tokenizer   in(file, text.data(), text.data() + text.size(), 1, true);
      MeshBuilder out(file);

      const Token keyword = in.next_word();
      if (!is_off_keyword(keyword))
        fail(file,
             keyword.line,
             "an OFF file must begin with 'OFF', found " + quoted(keyword));
      if (in.peek().is("BINARY"))
        fail(file, keyword.line, "binary OFF is not supported; write ASCII");

      // The counts may follow OFF on its line or stand on the next one; the
      // number of edges is optional and unused.
      const std::size_t n_vertices = in.count("the number of vertices");
      const std::size_t n_faces    = in.count("the number of faces");
      in.next_on_line();
      in.skip_line();
      out.reserve(n_vertices, n_faces, text.size());

      read_counted(file,
                   n_vertices,
                   "vertices",
                   [&](std::size_t)
                   {
                     const unsigned int line = in.line_of_next();
                     const double       x    = in.number("a vertex coordinate");
                     const double y = in.number_on_line("a vertex coordinate");
                     const double z = in.number_on_line("a vertex coordinate");
                     out.add_vertex(x, y, z, line);
                     in.skip_line(); // colours, normals
                   });

      read_counted(file,
                   n_faces,
                   "faces",
                   [&](const std::size_t k)
                   {
                     const unsigned int line = in.line_of_next();
                     const std::size_t  n
                       = in.count("the number of vertices of a face");
                     out.polygons.start(k, line);
                     for (std::size_t i = 0; i < n; ++i)
                       out.polygons.push(in.integer_on_line("a vertex index"));
                     in.skip_line(); // colours
                   });
      return out.finish();
    }
  } // namespace surface_readers
} // namespace sulcus
