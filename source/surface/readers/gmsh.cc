// The reader of Gmsh .msh tetrahedral meshes: formats 2.2 and 4.1, each
// ASCII or binary. Elements other than tetrahedra (points, lines, the surface
// triangles Gmsh also stores) are skipped; physical groups are not used, the
// whole volume is the brain.
//
// This file has the entry point: $MeshFormat and the sections in turn; the
// nodes and elements are read in gmsh_ascii.cc and gmsh_binary.cc.

#include "gmsh_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace gmsh
    {
      void
      expect_keyword(Tokenizer &in, const char *name)
      {
        const Token t = in.next_word();
        if (!t.is(name))
          fail(in.file,
               t.line,
               std::string("expected ") + name + ", found " + quoted(t));
      }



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
    } // namespace gmsh



    namespace
    {
      using namespace gmsh;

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
