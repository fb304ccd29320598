// The readers of Medit .mesh and Netgen neutral tetrahedral meshes (as used
// by the Tallinen-family brain codes). Elements other than tetrahedra (the
// boundary triangles these formats also store) are skipped.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      /** Netgen neutral: counts and records, 1-based vertex numbers. */
      TetMesh
      read_netgen(const std::string &file, const std::string &text)
      {
        Tokenizer   in(file, text.data(), text.data() + text.size(), 1, true);
        MeshBuilder out(file, "tetrahedron", 1);
        const std::size_t n_points = in.count("the number of points");
        read_counted(file,
                     n_points,
                     "points",
                     [&](std::size_t)
                     {
                       const unsigned int line = in.line_of_next();
                       const double       x = in.number("a point coordinate");
                       const double y = in.number_on_line("a point coordinate");
                       const double z = in.number_on_line("a point coordinate");
                       out.add_vertex(x, y, z, line);
                       in.skip_line();
                     });
        const std::size_t n_tets = in.count("the number of tetrahedra");
        read_counted(
          file,
          n_tets,
          "tetrahedra",
          [&](const std::size_t k)
          {
            // "material v1 v2 v3 v4" (Netgen) or "v1 v2 v3 v4".
            const unsigned int     line = in.line_of_next();
            std::vector<long long> numbers;
            numbers.push_back(in.integer("a vertex number"));
            for (Token t = in.next_on_line(); !t.empty(); t = in.next_on_line())
              numbers.push_back(in.to_integer(t, "a vertex number"));
            if (numbers.size() != 4 && numbers.size() != 5)
              fail(file,
                   line,
                   "a tetrahedron line has " + std::to_string(numbers.size())
                     + " numbers; expected 4 vertex numbers, "
                       "optionally after a material number");
            out.polygons.start(k + 1, line); // 1-based, as in the file
            for (std::size_t i = numbers.size() - 4; i < numbers.size(); ++i)
              out.polygons.push(numbers[i] - 1);
          });
        // The boundary triangles that may follow are not needed.
        return out.finish_tetrahedra();
      }

      /** Medit: keyword sections, 1-based vertex numbers, a reference last. */
      TetMesh
      read_medit(const std::string &file, const std::string &text)
      {
        Tokenizer   in(file, text.data(), text.data() + text.size(), 1, true);
        MeshBuilder out(file, "tetrahedron", 1);
        in.next_word(); // MeshVersionFormatted
        const Token version = in.next_word();
        if (version.is("2") == false && version.is("1") == false)
          fail(file,
               version.line,
               "MeshVersionFormatted " + version.str()
                 + " is not supported (1 or 2)");
        // Widths of the sections we skip: numbers per record.
        static const std::pair<const char *, unsigned int> skipped[]
          = {{"Edges", 3},
             {"Triangles", 4},
             {"Quadrilaterals", 5},
             {"Hexahedra", 9},
             {"Corners", 1},
             {"RequiredVertices", 1},
             {"RequiredEdges", 1},
             {"Ridges", 1},
             {"Normals", 3},
             {"Tangents", 3},
             {"NormalAtVertices", 2},
             {"TangentAtEdges", 3}};
        bool seen_dimension = false;
        for (Token key = in.next(); !key.empty() && !key.is("End");
             key       = in.next())
        {
          if (key.is("Dimension"))
          {
            const std::size_t d = in.count("the dimension");
            if (d != 3)
              fail(file,
                   key.line,
                   "Dimension " + std::to_string(d)
                     + ": a volume mesh must be 3-dimensional");
            seen_dimension = true;
          }
          else if (key.is("Vertices"))
          {
            const std::size_t n = in.count("the number of vertices");
            read_counted(file,
                         n,
                         "vertices",
                         [&](std::size_t)
                         {
                           const unsigned int line = in.line_of_next();
                           const double x = in.number("a vertex coordinate");
                           const double y = in.number_on_line("a coordinate");
                           const double z = in.number_on_line("a coordinate");
                           in.integer_on_line("a vertex reference");
                           out.add_vertex(x, y, z, line);
                         });
          }
          else if (key.is("Tetrahedra"))
          {
            const std::size_t n = in.count("the number of tetrahedra");
            read_counted(file,
                         n,
                         "tetrahedra",
                         [&](const std::size_t k)
                         {
                           const unsigned int line = in.line_of_next();
                           out.polygons.start(k + 1,
                                              line); // 1-based, as in the file
                           out.polygons.push(in.integer("a vertex number") - 1);
                           for (unsigned int i = 1; i < 4; ++i)
                             out.polygons.push(
                               in.integer_on_line("a vertex number") - 1);
                           in.integer_on_line("a tetrahedron reference");
                         });
          }
          else
          {
            unsigned int width = 0;
            for (const auto &[name, w] : skipped)
              if (key.is(name))
                width = w;
            if (width == 0)
              fail(file, key.line, "unknown Medit section " + quoted(key));
            const std::size_t n = in.count("the number of records");
            read_counted(file,
                         n * width,
                         "numbers of section " + key.str(),
                         [&](std::size_t) { in.next_word(); });
          }
        }
        if (!seen_dimension)
          fail(file, 0, "no Dimension section");
        return out.finish_tetrahedra();
      }
    } // namespace



    TetMesh
    read_medit_or_netgen(const std::string &file, const std::string &text)
    {
      Tokenizer   in(file, text.data(), text.data() + text.size(), 1, true);
      const Token first = in.next_word();
      if (first.is("MeshVersionFormatted"))
        return read_medit(file, text);
      if (std::isdigit(static_cast<unsigned char>(*first.begin)))
        return read_netgen(file, text);
      fail(file,
           first.line,
           "neither Medit (MeshVersionFormatted ...) nor Netgen neutral (a "
           "number of points first): found "
             + quoted(first));
    }
  } // namespace surface_readers
} // namespace sulcus
