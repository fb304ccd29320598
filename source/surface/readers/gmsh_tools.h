// Internal to the Gmsh reader: what its entry point (gmsh.cc) and the
// section readers of ASCII (gmsh_ascii.cc) and binary files (gmsh_binary.cc)
// share -- the format of the file, node tags, adding a tetrahedron -- and
// the section readers themselves.

#ifndef sulcus_surface_readers_gmsh_tools_h
#define sulcus_surface_readers_gmsh_tools_h

#include "reader_tools.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace sulcus
{
  namespace surface_readers
  {
    /** The parts of read_msh(), one file per kind of data. */
    namespace gmsh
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
      expect_keyword(Tokenizer &in, const char *name);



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



      /** A count in a section header against what its blocks hold. */
      void
      check_block_total(const std::string &file,
                        const unsigned int line,
                        const char        *section,
                        const std::size_t  announced,
                        const std::size_t  held,
                        const char        *what);



      /* ---------------------------------------------------------------- */
      /*  ASCII sections (gmsh_ascii.cc)                                   */
      /* ---------------------------------------------------------------- */

      /**
       * The records of $Nodes or $Elements after the section's name, up to
       * but not including its end, which read_msh() expects.
       */
      void
      read_msh2_nodes(Tokenizer &in, MeshBuilder &out, TagMap &tags);

      void
      read_msh2_elements(Tokenizer &in, MeshBuilder &out, const TagMap &tags);

      void
      read_msh4_nodes(Tokenizer &in, MeshBuilder &out, TagMap &tags);

      void
      read_msh4_elements(Tokenizer &in, MeshBuilder &out, const TagMap &tags);



      /* ---------------------------------------------------------------- */
      /*  Binary sections (gmsh_binary.cc)                                 */
      /* ---------------------------------------------------------------- */

      /**
       * The binary sections are read up to and including their end
       * ($EndNodes, $EndElements, $EndEntities).
       */
      void
      read_msh2_binary_nodes(Tokenizer        &in,
                             const GmshFormat &format,
                             MeshBuilder      &out,
                             TagMap           &tags);

      /**
       * Format 2.2 binary elements come in blocks of one type: a header
       * (type, number of elements, number of tags), then per element its
       * tag, its tags and its nodes.
       */
      void
      read_msh2_binary_elements(Tokenizer        &in,
                                const GmshFormat &format,
                                MeshBuilder      &out,
                                const TagMap     &tags);

      /**
       * Format 4.1 binary entities (the CAD model's points, curves, surfaces
       * and volumes): not needed, but their records have to be read to find
       * where the section ends.
       */
      void
      skip_msh4_binary_entities(Tokenizer &in, const GmshFormat &format);

      void
      read_msh4_binary_nodes(Tokenizer        &in,
                             const GmshFormat &format,
                             MeshBuilder      &out,
                             TagMap           &tags);

      void
      read_msh4_binary_elements(Tokenizer        &in,
                                const GmshFormat &format,
                                MeshBuilder      &out,
                                const TagMap     &tags);
    } // namespace gmsh
  }   // namespace surface_readers
} // namespace sulcus

#endif
