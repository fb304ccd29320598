// The reader of Gmsh .msh tetrahedral meshes: formats 2.2 and 4.1, each
// ASCII or binary. Elements other than tetrahedra (points, lines, the surface
// triangles Gmsh also stores) are skipped; physical groups are not used, the
// whole volume is the brain.

#include "reader_tools.h"

#include <iterator>
#include <unordered_map>

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      constexpr long long gmsh_tetrahedron = 4;

      /** What $MeshFormat says about the rest of the file. */
      struct GmshFormat
      {
        bool        version_2 = false; ///< 2.2; otherwise 4.1
        bool        binary    = false;
        bool        swap      = false; ///< binary data in the other byte order
        const char *end       = nullptr;
      };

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
       * The nodes of a Gmsh element type: binary files give no count per
       * element, so a block of another type can only be skipped with it.
       */
      unsigned int
      nodes_of_element_type(const std::string &file,
                            const unsigned int line,
                            const long long    type)
      {
        static constexpr unsigned int nodes[]
          = {0, 2,  3,  4,  4, 8,  6,  5,  3,  6,  9, 10, 27, 18, 14, 1,
             8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5,  6,  20, 35, 56};
        if (type < 1 || type >= static_cast<long long>(std::size(nodes)))
          fail(file,
               line,
               "element type " + std::to_string(type)
                 + " is not a Gmsh element type (1 to 31); binary data "
                   "cannot be read past it");
        return nodes[type];
      }

      /**
       * Gmsh numbers nodes by tags that need not be contiguous: map them to
       * 0-based positions, refusing duplicates. Tags up to a few times the
       * number of nodes go into a table, sparse ones into a hash map, so a
       * corrupt tag cannot make us allocate its size.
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
          const bool in_table = dense(tag, 8 * index + 1024);
          const bool fresh
            = in_table ? position[tag] < 0 : sparse.emplace(tag, index).second;
          if (!fresh)
            fail(file, line, "node tag " + std::to_string(tag) + " repeats");
          if (in_table)
            position[tag] = static_cast<long long>(index);
        }

        /** The 0-based position of @p tag, or -1 if unknown. */
        long long
        operator()(const long long tag) const
        {
          if (tag >= 0 && static_cast<std::size_t>(tag) < position.size()
              && position[tag] >= 0)
            return position[tag];
          const auto p = sparse.find(tag);
          return p == sparse.end() ? -1 : p->second;
        }

      private:
        /** Whether @p tag lives in the table, grown up to @p limit. */
        bool
        dense(const long long tag, const std::size_t limit)
        {
          if (static_cast<std::size_t>(tag) < position.size())
            return true;
          if (static_cast<std::size_t>(tag) >= limit)
            return false;
          position.resize(std::min<std::size_t>(2 * tag + 1, limit), -1);
          return true;
        }

        std::vector<long long>                   position;
        std::unordered_map<long long, long long> sparse;
      };

      /**
       * Add a tetrahedron of element tag @p element whose four node tags
       * @p next_tag gives (from text or binary data); an unknown tag is
       * reported with the element tag and line.
       */
      template <typename NextTag>
      void
      add_tetrahedron(const std::string &file,
                      MeshBuilder       &out,
                      const TagMap      &tags,
                      const long long    element,
                      const unsigned int line,
                      NextTag          &&next_tag)
      {
        out.polygons.start(out.polygons.size(), line);
        for (unsigned int k = 0; k < 4; ++k)
        {
          const long long tag = next_tag();
          const long long v   = tags(tag);
          if (v < 0)
            fail(file,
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

      /** A count in a section header against what its blocks hold. */
      void
      check_block_total(const std::string &file,
                        const unsigned int line,
                        const char        *section,
                        const std::size_t  announced,
                        const std::size_t  held,
                        const char        *what)
      {
        if (held != announced)
          fail(file,
               line,
               std::string(section) + " announces " + std::to_string(announced)
                 + " " + what + ", but its blocks hold "
                 + std::to_string(held));
      }



      /* ---------------------------------------------------------------- */
      /*  ASCII                                                            */
      /* ---------------------------------------------------------------- */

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
      }

      void
      read_msh2_elements(Tokenizer &in, MeshBuilder &out, const TagMap &tags)
      {
        const std::size_t n = in.count("the number of elements");
        read_counted(
          in.file,
          n,
          "elements",
          [&](const std::size_t i)
          {
            check_not_ended(in, "$Elements", n, i, "elements");
            const unsigned int line    = in.line_of_next();
            const long long    element = in.integer("an element tag");
            const long long    type    = in.integer_on_line("a type");
            const std::size_t  n_tags  = in.count_on_line("the number of tags");
            for (std::size_t k = 0; k < n_tags; ++k)
              in.integer_on_line("a tag");
            if (type == gmsh_tetrahedron)
              add_tetrahedron(in.file,
                              out,
                              tags,
                              element,
                              line,
                              [&] { return in.integer_on_line("a node tag"); });
            in.skip_line();
          });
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
        check_block_total(
          in.file, in.line(), "$Nodes", n_nodes, index, "nodes");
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
                             add_tetrahedron(in.file,
                                             out,
                                             tags,
                                             element,
                                             line,
                                             [&] {
                                               return in.integer_on_line(
                                                 "a node tag");
                                             });
                           in.skip_line();
                         });
          });
      }



      /* ---------------------------------------------------------------- */
      /*  Binary                                                           */
      /* ---------------------------------------------------------------- */

      /**
       * The binary payload of one section: 4-byte integers, 8-byte sizes
       * (format 4.1) and doubles in the writer's byte order. It starts on
       * the line after the section's text header; finish() hands the
       * position after it back to the Tokenizer, which reads the section
       * end.
       */
      class GmshBinary
      {
      public:
        GmshBinary(Tokenizer &in, const GmshFormat &format)
            : in(in)
            , data((in.skip_line(), in.position()), format.end, format.swap)
            , line(in.line())
        {
        }

        long long
        integer()
        {
          return data.value<long long>(Scalar::int32, "an integer");
        }

        /** A size_t of format 4.1, as a signed tag or count. */
        long long
        size()
        {
          return data.value<long long>(Scalar::uint64, "a size");
        }

        /** A count of format 4.1, refused if it is negative as a tag. */
        std::size_t
        count(const char *what)
        {
          const long long n = size();
          if (n < 0)
            fail(in.file,
                 line,
                 std::string(what) + " is " + std::to_string(n)
                   + ": not a count");
          return static_cast<std::size_t>(n);
        }

        double
        real()
        {
          return data.value<double>(Scalar::float64, "a coordinate");
        }

        void
        skip(const Scalar type, const long long n)
        {
          if (n < 0)
            fail(in.file,
                 line,
                 "a negative count (" + std::to_string(n) + ") in binary data");
          data.skip(type, static_cast<std::size_t>(n));
        }

        /** Three coordinates, read in order. */
        void
        add_vertex(MeshBuilder &out)
        {
          const double x = real();
          const double y = real();
          const double z = real();
          out.add_vertex(x, y, z, line);
        }

        /**
         * The nodes of element @p element of Gmsh @p type (of @p nodes
         * nodes), stored as @p tag_type (int32 in 2.2, size_t in 4.1): a
         * tetrahedron is added to @p out, any other element skipped.
         */
        void
        element_nodes(MeshBuilder       &out,
                      const TagMap      &tags,
                      const long long    type,
                      const unsigned int nodes,
                      const long long    element,
                      const Scalar       tag_type)
        {
          if (type == gmsh_tetrahedron)
            add_tetrahedron(in.file,
                            out,
                            tags,
                            element,
                            line,
                            [&] {
                              return data.value<long long>(tag_type, "a tag");
                            });
          else
            data.skip(tag_type, nodes);
        }

        void
        finish(const char *section_end)
        {
          in.jump_to(data.position());
          expect_keyword(in, section_end);
        }

        Tokenizer         &in;
        BinaryReader       data;
        const unsigned int line; ///< of the data's start, for messages
      };

      void
      read_msh2_binary_nodes(Tokenizer        &in,
                             const GmshFormat &format,
                             MeshBuilder      &out,
                             TagMap           &tags)
      {
        const std::size_t n = in.count("the number of nodes");
        GmshBinary        b(in, format);
        read_counted(in.file,
                     n,
                     "nodes",
                     [&](const std::size_t i)
                     {
                       tags.add(in.file, b.integer(), i, b.line);
                       b.add_vertex(out);
                     });
        b.finish("$EndNodes");
      }

      /**
       * Format 2.2 binary elements come in blocks of one type: a header
       * (type, number of elements, number of tags), then per element its
       * tag, its tags and its nodes.
       */
      void
      read_msh2_binary_elements(Tokenizer        &in,
                                const GmshFormat &format,
                                MeshBuilder      &out,
                                const TagMap     &tags)
      {
        const std::size_t n = in.count("the number of elements");
        GmshBinary        b(in, format);
        long long         type = 0, n_tags = 0, left = 0;
        unsigned int      nodes = 0;
        read_counted(
          in.file,
          n,
          "elements",
          [&](const std::size_t i)
          {
            if (left == 0)
            {
              type   = b.integer();
              left   = b.integer();
              n_tags = b.integer();
              nodes  = nodes_of_element_type(in.file, b.line, type);
              if (left < 1 || static_cast<std::size_t>(left) > n - i)
                fail(in.file,
                     b.line,
                     "a binary element block announces " + std::to_string(left)
                       + " elements of type " + std::to_string(type) + " after "
                       + std::to_string(i) + " of the " + std::to_string(n)
                       + " of $Elements");
            }
            --left;
            const long long element = b.integer();
            b.skip(Scalar::int32, n_tags);
            b.element_nodes(out, tags, type, nodes, element, Scalar::int32);
          });
        b.finish("$EndElements");
      }

      /**
       * Format 4.1 binary entities (the CAD model's points, curves, surfaces
       * and volumes): not needed, but their records have to be read to find
       * where the section ends.
       */
      void
      skip_msh4_binary_entities(Tokenizer &in, const GmshFormat &format)
      {
        GmshBinary  b(in, format);
        std::size_t counts[4];
        for (std::size_t &c : counts)
          c = b.count("the number of entities");
        for (unsigned int dim = 0; dim < 4; ++dim)
          read_counted(in.file,
                       counts[dim],
                       "entities of dimension " + std::to_string(dim),
                       [&](std::size_t)
                       {
                         b.integer(); // tag
                         b.skip(Scalar::float64, dim == 0 ? 3 : 6);
                         b.skip(Scalar::int32, b.size()); // physical tags
                         if (dim > 0)
                           b.skip(Scalar::int32, b.size()); // its boundary
                       });
        b.finish("$EndEntities");
      }

      void
      read_msh4_binary_nodes(Tokenizer        &in,
                             const GmshFormat &format,
                             MeshBuilder      &out,
                             TagMap           &tags)
      {
        GmshBinary        b(in, format);
        const std::size_t n_blocks = b.count("the number of node blocks");
        const std::size_t n_nodes  = b.count("the number of nodes");
        b.size(); // smallest and largest tag
        b.size();
        std::size_t index = 0;
        read_counted(
          in.file,
          n_blocks,
          "node blocks",
          [&](std::size_t)
          {
            const long long dim = b.integer();
            b.integer(); // entity tag
            const bool             parametric = b.integer() != 0;
            const std::size_t      n          = b.count("the number of nodes");
            std::vector<long long> block_tags;
            read_counted(in.file,
                         n,
                         "node tags",
                         [&](std::size_t) { block_tags.push_back(b.size()); });
            read_counted(in.file,
                         n,
                         "node coordinates",
                         [&](const std::size_t k)
                         {
                           b.add_vertex(out);
                           if (parametric)
                             b.skip(Scalar::float64, dim);
                           tags.add(in.file, block_tags[k], index++, b.line);
                         });
          });
        check_block_total(in.file, b.line, "$Nodes", n_nodes, index, "nodes");
        b.finish("$EndNodes");
      }

      void
      read_msh4_binary_elements(Tokenizer        &in,
                                const GmshFormat &format,
                                MeshBuilder      &out,
                                const TagMap     &tags)
      {
        GmshBinary        b(in, format);
        const std::size_t n_blocks   = b.count("the number of element blocks");
        const std::size_t n_elements = b.count("the number of elements");
        b.size(); // smallest and largest tag
        b.size();
        std::size_t held = 0;
        read_counted(in.file,
                     n_blocks,
                     "element blocks",
                     [&](std::size_t)
                     {
                       b.integer(); // entity dimension and tag
                       b.integer();
                       const long long    type = b.integer();
                       const std::size_t  n = b.count("the number of elements");
                       const unsigned int nodes
                         = nodes_of_element_type(in.file, b.line, type);
                       read_counted(in.file,
                                    n,
                                    "elements",
                                    [&](std::size_t)
                                    {
                                      const long long element = b.size();
                                      b.element_nodes(out,
                                                      tags,
                                                      type,
                                                      nodes,
                                                      element,
                                                      Scalar::uint64);
                                    });
                       held += n;
                     });
        check_block_total(
          in.file, b.line, "$Elements", n_elements, held, "elements");
        b.finish("$EndElements");
      }



      /**
       * Read $MeshFormat: the version, ASCII or binary, and for binary files
       * the byte order from the integer 1 that follows the format line.
       */
      GmshFormat
      read_msh_format(Tokenizer &in, const std::string &text)
      {
        GmshFormat  format;
        const Token start = in.next_word();
        if (!start.is("$MeshFormat"))
          fail(in.file,
               start.line,
               "a Gmsh file begins with $MeshFormat, found " + quoted(start));
        const Token       version   = in.next_word();
        const std::size_t file_type = in.count_on_line("the file type");
        const std::size_t data_size = in.count_on_line("the data size");
        format.version_2            = version.str().rfind("2", 0) == 0;
        if (!format.version_2 && version.str().rfind("4", 0) != 0)
          fail(in.file,
               version.line,
               "Gmsh format " + version.str()
                 + " is not supported (2.2 or 4.1)");
        if (file_type > 1)
          fail(in.file,
               version.line,
               "file type " + std::to_string(file_type)
                 + " is neither 0 (ASCII) nor 1 (binary)");
        format.binary = file_type == 1;
        format.end    = text.data() + text.size();
        in.skip_line();
        if (format.binary)
        {
          if (data_size != 8)
            fail(in.file,
                 version.line,
                 "binary data size " + std::to_string(data_size)
                   + " is not supported (8)");
          const char *p = in.position();
          if (format.end - p < 4)
            throw Truncated{in.line()};
          if (load<std::int32_t>(p, false) != 1)
          {
            if (load<std::int32_t>(p, true) != 1)
              fail(in.file,
                   in.line(),
                   "a binary Gmsh file has the integer 1 after its format "
                   "line; this one has not");
            format.swap = true;
          }
          in.jump_to(p + 4);
        }
        expect_keyword(in, "$EndMeshFormat");
        return format;
      }
    } // namespace



    TetMesh
    read_msh(const std::string &file, const std::string &text)
    {
      Tokenizer        in(file, text.data(), text.data() + text.size());
      MeshBuilder      out(file, "tetrahedron");
      TagMap           tags;
      const GmshFormat format = read_msh_format(in, text);

      bool seen_nodes = false, seen_elements = false;
      for (Token key = in.next(); !key.empty(); key = in.next())
      {
        if (key.is("$Nodes"))
        {
          if (!format.binary)
          {
            (format.version_2 ? read_msh2_nodes
                              : read_msh4_nodes)(in, out, tags);
            expect_keyword(in, "$EndNodes");
          }
          else if (format.version_2)
            read_msh2_binary_nodes(in, format, out, tags);
          else
            read_msh4_binary_nodes(in, format, out, tags);
          seen_nodes = true;
        }
        else if (key.is("$Elements"))
        {
          if (!seen_nodes)
            fail(file, key.line, "$Elements before $Nodes");
          if (!format.binary)
          {
            (format.version_2 ? read_msh2_elements
                              : read_msh4_elements)(in, out, tags);
            expect_keyword(in, "$EndElements");
          }
          else if (format.version_2)
            read_msh2_binary_elements(in, format, out, tags);
          else
            read_msh4_binary_elements(in, format, out, tags);
          seen_elements = true;
        }
        else if (key.is("$Entities") && format.binary && !format.version_2)
          skip_msh4_binary_entities(in, format);
        else if (key.str().rfind("$", 0) == 0)
          skip_section(in, key, ("$End" + key.str().substr(1)).c_str());
        else
          fail(file, key.line, "expected a section, found " + quoted(key));
      }
      if (!seen_elements)
        fail(file, 0, "no $Elements section");
      return out.finish_tetrahedra();
    }
  } // namespace surface_readers
} // namespace sulcus
