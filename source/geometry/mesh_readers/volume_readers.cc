// The readers of tetrahedral volume meshes: Gmsh .msh (ASCII, format 2.2
// and 4.1), Medit .mesh and Netgen neutral (as used by the Tallinen-family
// brain codes). Elements other than tetrahedra (the surface triangles, points,
// lines these formats also store) are skipped.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      constexpr long long gmsh_tetrahedron = 4;

      /** Expect the section end @p name ("$EndNodes") as the next word. */
      void
      expect_keyword(Tokenizer &in, const char *name)
      {
        const Token t = in.next_word();
        if (!t.is(name))
          fail(in.file,
               t.line,
               std::string("expected ") + name + ", found " + quoted(t));
      }

      /** Skip everything up to and including the word @p name. */
      void
      skip_section(Tokenizer &in, const Token &start, const char *name)
      {
        for (Token t = in.next(); !t.is(name); t = in.next())
          if (t.empty())
            fail(in.file,
                 start.line,
                 "section " + start.str() + " has no " + name);
      }

      /**
       * Gmsh numbers nodes by tags that need not be contiguous: map them to
       * 0-based positions, refusing duplicates.
       */
      class TagMap
      {
      public:
        void
        add(const std::string &file,
            const long long    tag,
            const std::size_t  index,
            const unsigned int line)
        {
          if (tag < 1)
            fail(file,
                 line,
                 "node tag " + std::to_string(tag) + " is not positive");
          if (static_cast<std::size_t>(tag) >= position.size())
            position.resize(2 * tag + 1, -1);
          if (position[tag] >= 0)
            fail(file, line, "node tag " + std::to_string(tag) + " repeats");
          position[tag] = static_cast<long long>(index);
        }

        /** The 0-based position of @p tag, or -1 - tag if unknown. */
        long long
        operator()(const long long tag) const
        {
          if (tag < 0 || static_cast<std::size_t>(tag) >= position.size()
              || position[tag] < 0)
            return -1 - tag;
          return position[tag];
        }

      private:
        std::vector<long long> position;
      };

      /**
       * Add a tetrahedron whose node tags are read from the current line;
       * an unknown tag is reported with the element tag and line.
       */
      void
      add_tetrahedron(Tokenizer         &in,
                      MeshBuilder       &out,
                      const TagMap      &tags,
                      const long long    element,
                      const unsigned int line)
      {
        out.polygons.start(out.polygons.size(), line);
        for (unsigned int k = 0; k < 4; ++k)
        {
          const long long tag = in.integer_on_line("a node tag");
          const long long v   = tags(tag);
          if (v < 0)
            fail(in.file,
                 line,
                 "element " + std::to_string(element) + " refers to node "
                   + std::to_string(tag) + ", which $Nodes does not define");
          out.polygons.push(v);
        }
      }

      /** A section that ends before the records its count announced. */
      void
      check_not_ended(Tokenizer        &in,
                      const char       *section,
                      const std::size_t announced,
                      const std::size_t read,
                      const char       *what)
      {
        const Token next = in.peek();
        if (!next.empty() && *next.begin == '$')
          fail(in.file,
               in.line_of_next(),
               std::string(section) + " announces " + std::to_string(announced)
                 + " " + what + ", but " + next.str() + " follows after "
                 + std::to_string(read));
      }

      void
      read_msh2_nodes(Tokenizer &in, MeshBuilder &out, TagMap &tags)
      {
        const std::size_t n = in.count("the number of nodes");
        read_counted(in.file,
                     n,
                     "nodes",
                     [&](const std::size_t i)
                     {
                       check_not_ended(in, "$Nodes", n, i, "nodes");
                       const unsigned int line = in.line_of_next();
                       tags.add(in.file, in.integer("a node tag"), i, line);
                       const double x = in.number_on_line("a node coordinate");
                       const double y = in.number_on_line("a node coordinate");
                       const double z = in.number_on_line("a node coordinate");
                       out.add_vertex(x, y, z, line);
                     });
        expect_keyword(in, "$EndNodes");
      }

      void
      read_msh2_elements(Tokenizer &in, MeshBuilder &out, const TagMap &tags)
      {
        const std::size_t n = in.count("the number of elements");
        read_counted(in.file,
                     n,
                     "elements",
                     [&](const std::size_t i)
                     {
                       check_not_ended(in, "$Elements", n, i, "elements");
                       const unsigned int line   = in.line_of_next();
                       const long long   element = in.integer("an element tag");
                       const long long   type    = in.integer_on_line("a type");
                       const std::size_t n_tags
                         = in.count_on_line("the number of tags");
                       for (std::size_t k = 0; k < n_tags; ++k)
                         in.integer_on_line("a tag");
                       if (type == gmsh_tetrahedron)
                         add_tetrahedron(in, out, tags, element, line);
                       in.skip_line();
                     });
        expect_keyword(in, "$EndElements");
      }

      void
      read_msh4_nodes(Tokenizer &in, MeshBuilder &out, TagMap &tags)
      {
        const std::size_t n_blocks = in.count("the number of entity blocks");
        const std::size_t n_nodes  = in.count("the number of nodes");
        in.skip_line(); // min and max tag
        std::size_t index = 0;
        read_counted(
          in.file,
          n_blocks,
          "node blocks",
          [&](std::size_t)
          {
            in.integer("an entity dimension");
            in.integer_on_line("an entity tag");
            const bool parametric
              = in.integer_on_line("a parametric flag") != 0;
            const std::size_t n = in.count_on_line("the number of nodes");
            std::vector<std::pair<long long, unsigned int>> block_tags;
            read_counted(in.file,
                         n,
                         "node tags",
                         [&](std::size_t)
                         {
                           const unsigned int line = in.line_of_next();
                           block_tags.emplace_back(in.integer("a node tag"),
                                                   line);
                         });
            read_counted(in.file,
                         n,
                         "node coordinates",
                         [&](const std::size_t k)
                         {
                           const unsigned int line = in.line_of_next();
                           const double x = in.number("a node coordinate");
                           const double y = in.number_on_line("a coordinate");
                           const double z = in.number_on_line("a coordinate");
                           if (parametric)
                             in.skip_line();
                           out.add_vertex(x, y, z, line);
                           tags.add(in.file,
                                    block_tags[k].first,
                                    index++,
                                    line);
                         });
          });
        if (index != n_nodes)
          fail(in.file,
               in.line(),
               "$Nodes announces " + std::to_string(n_nodes)
                 + " nodes, but its blocks hold " + std::to_string(index));
        expect_keyword(in, "$EndNodes");
      }

      void
      read_msh4_elements(Tokenizer &in, MeshBuilder &out, const TagMap &tags)
      {
        const std::size_t n_blocks = in.count("the number of entity blocks");
        in.skip_line(); // number of elements, min and max tag
        read_counted(
          in.file,
          n_blocks,
          "element blocks",
          [&](std::size_t)
          {
            in.integer("an entity dimension");
            in.integer_on_line("an entity tag");
            const long long   type = in.integer_on_line("a type");
            const std::size_t n    = in.count_on_line("the number of elements");
            read_counted(in.file,
                         n,
                         "elements",
                         [&](std::size_t)
                         {
                           const unsigned int line = in.line_of_next();
                           const long long    element
                             = in.integer("an element tag");
                           if (type == gmsh_tetrahedron)
                             add_tetrahedron(in, out, tags, element, line);
                           in.skip_line();
                         });
          });
        expect_keyword(in, "$EndElements");
      }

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
    read_msh(const std::string &file, const std::string &text)
    {
      Tokenizer   in(file, text.data(), text.data() + text.size());
      MeshBuilder out(file, "tetrahedron");
      TagMap      tags;

      const Token start = in.next_word();
      if (!start.is("$MeshFormat"))
        fail(file,
             start.line,
             "a Gmsh file begins with $MeshFormat, found " + quoted(start));
      const Token       version = in.next_word();
      const std::size_t binary  = in.count_on_line("the file type");
      in.skip_line();
      const bool v2 = version.str().rfind("2", 0) == 0;
      const bool v4 = version.str().rfind("4", 0) == 0;
      if (!v2 && !v4)
        fail(file,
             version.line,
             "Gmsh format " + version.str() + " is not supported (2.2 or 4.1)");
      if (binary != 0)
        fail(file,
             version.line,
             "binary Gmsh files are not supported; save as ASCII");
      expect_keyword(in, "$EndMeshFormat");

      bool seen_nodes = false, seen_elements = false;
      for (Token key = in.next(); !key.empty(); key = in.next())
      {
        if (key.is("$Nodes"))
        {
          (v2 ? read_msh2_nodes : read_msh4_nodes)(in, out, tags);
          seen_nodes = true;
        }
        else if (key.is("$Elements"))
        {
          if (!seen_nodes)
            fail(file, key.line, "$Elements before $Nodes");
          (v2 ? read_msh2_elements : read_msh4_elements)(in, out, tags);
          seen_elements = true;
        }
        else if (key.str().rfind("$", 0) == 0)
          skip_section(in, key, ("$End" + key.str().substr(1)).c_str());
        else
          fail(file, key.line, "expected a section, found " + quoted(key));
      }
      if (!seen_elements)
        fail(file, 0, "no $Elements section");
      return out.finish_tetrahedra();
    }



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
