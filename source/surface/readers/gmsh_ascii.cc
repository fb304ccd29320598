// The ASCII sections of Gmsh .msh files, formats 2.2 and 4.1: the nodes and
// the elements, of which only the tetrahedra are kept.

#include "gmsh_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace gmsh
    {
      namespace
      {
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
                 std::string(section) + " announces "
                   + std::to_string(announced) + " " + what + ", but "
                   + next.str() + " follows after " + std::to_string(read));
        }
      } // namespace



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
    } // namespace gmsh
  }   // namespace surface_readers
} // namespace sulcus
