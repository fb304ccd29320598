// The binary sections of Gmsh .msh files, formats 2.2 and 4.1: the nodes,
// the elements (only the tetrahedra are kept) and, in 4.1, the entities,
// which are skipped. The data follow the writer's byte order.

#include "gmsh_tools.h"

#include <iterator>

namespace sulcus
{
  namespace surface_readers
  {
    namespace gmsh
    {
      namespace
      {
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
                   "a negative count (" + std::to_string(n)
                     + ") in binary data");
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
      } // namespace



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
    } // namespace gmsh
  }   // namespace surface_readers
} // namespace sulcus
