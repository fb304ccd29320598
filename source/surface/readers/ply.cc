// The reader of PLY surfaces: ASCII, binary little and big endian.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      bool
      parse_ply_type(const std::string &name, Scalar &type)
      {
        static const std::pair<const char *, Scalar> table[]
          = {{"char", Scalar::int8},
             {"int8", Scalar::int8},
             {"uchar", Scalar::uint8},
             {"uint8", Scalar::uint8},
             {"short", Scalar::int16},
             {"int16", Scalar::int16},
             {"ushort", Scalar::uint16},
             {"uint16", Scalar::uint16},
             {"int", Scalar::int32},
             {"int32", Scalar::int32},
             {"uint", Scalar::uint32},
             {"uint32", Scalar::uint32},
             {"float", Scalar::float32},
             {"float32", Scalar::float32},
             {"double", Scalar::float64},
             {"float64", Scalar::float64}};
        return find_scalar(table, name, type);
      }



      struct PlyProperty
      {
        std::string name;
        Scalar      type       = Scalar::float32; ///< of the entries for a list
        bool        is_list    = false;
        Scalar      count_type = Scalar::uint8;
      };



      struct PlyElement
      {
        std::string              name;
        std::size_t              count = 0;
        unsigned int             line  = 0;
        std::vector<PlyProperty> properties;
      };



      enum class PlyFormat
      {
        ascii,
        binary_little_endian,
        binary_big_endian
      };



      Scalar
      ply_type(const Tokenizer &in, const Token &t)
      {
        Scalar type = Scalar::float32;
        if (!parse_ply_type(t.str(), type))
          fail(in.file,
               t.line,
               "unknown PLY property type " + quoted(t)
                 + " (known: char uchar short ushort int uint float double, "
                   "int8 ... float64)");
        return type;
      }



      Token
      read_ply_name(Tokenizer &in, const char *what)
      {
        const Token t = in.next_on_line();
        if (t.empty())
          fail(in.file,
               t.line,
               std::string("expected ") + what + ", found end of line");
        return t;
      }



      PlyProperty
      read_ply_property(Tokenizer &in)
      {
        PlyProperty p;
        const Token t = in.next_on_line();
        if (t.is("list"))
        {
          p.is_list    = true;
          p.count_type = ply_type(in, in.next_on_line());
          p.type       = ply_type(in, in.next_on_line());
          // Integers only, so that no float is ever converted to a count.
          if (!is_integer(p.count_type))
            fail(in.file,
                 t.line,
                 "the length type of a PLY list must be an integer type");
        }
        else
          p.type = ply_type(in, t);
        p.name = read_ply_name(in, "a property name").str();
        return p;
      }



      /** Parse the header, leaving @p in at the first byte of the data. */
      PlyFormat
      read_ply_header(Tokenizer &in, std::vector<PlyElement> &elements)
      {
        const Token magic = in.next();
        if (!magic.is("ply") || magic.line != 1)
          fail(in.file, 1, "not a PLY file: the first line must be 'ply'");
        in.skip_line();

        bool      have_format = false;
        PlyFormat format      = PlyFormat::ascii;
        for (;;)
        {
          const Token key = in.next();
          if (key.empty())
            fail(in.file,
                 in.line(),
                 "unexpected end of file in the PLY header (no 'end_header')");
          if (key.is("end_header"))
          {
            in.skip_line();
            break;
          }
          else if (key.is("format"))
          {
            const Token f = in.next_on_line();
            if (f.is("ascii"))
              format = PlyFormat::ascii;
            else if (f.is("binary_little_endian"))
              format = PlyFormat::binary_little_endian;
            else if (f.is("binary_big_endian"))
              format = PlyFormat::binary_big_endian;
            else
              fail(
                in.file,
                f.line,
                "unknown PLY format " + quoted(f)
                  + " (known: ascii, binary_little_endian, binary_big_endian)");
            have_format = true;
          }
          else if (key.is("element"))
          {
            PlyElement e;
            e.line  = key.line;
            e.name  = read_ply_name(in, "an element name").str();
            e.count = in.count_on_line("the number of elements");
            elements.push_back(e);
          }
          else if (key.is("property"))
          {
            if (elements.empty())
              fail(in.file, key.line, "'property' before any 'element'");
            elements.back().properties.push_back(read_ply_property(in));
          }
          else if (!key.is("comment") && !key.is("obj_info"))
            fail(in.file,
                 key.line,
                 "unknown PLY header keyword " + quoted(key));
          in.skip_line();
        }
        if (!have_format)
          fail(in.file, 0, "the PLY header has no 'format' line");
        return format;
      }



      /** PLY values from ASCII text, with the interface of BinaryReader. */
      class PlyAsciiReader
      {
      public:
        explicit PlyAsciiReader(Tokenizer &in)
            : in(in)
        {
        }

        template <typename T>
        T
        value(const Scalar type, const char *what)
        {
          if (is_integer(type))
            return static_cast<T>(in.integer(what));
          return static_cast<T>(in.number(what));
        }

        void
        skip(const Scalar type, const std::size_t n)
        {
          for (std::size_t i = 0; i < n; ++i)
            value<double>(type, "a property value");
        }

        unsigned int
        line_of_next()
        {
          return in.line_of_next();
        }

      private:
        Tokenizer &in;
      };



      constexpr int ply_skip      = -1; ///< property role: not used
      constexpr int ply_face_list = 3;  ///< property role: the vertex indices

      /**
       * What each property of @p e is for: coordinate 0, 1, 2 of a vertex,
       * the vertex list of a face, or nothing.
       */
      std::vector<int>
      ply_roles(const std::string &file, const PlyElement &e)
      {
        std::vector<int> roles(e.properties.size(), ply_skip);
        const auto       find = [&](const char *name) -> int
        {
          for (std::size_t i = 0; i < e.properties.size(); ++i)
            if (e.properties[i].name == name)
              return static_cast<int>(i);
          return -1;
        };

        if (e.name == "vertex")
          for (int c = 0; c < 3; ++c)
          {
            const char *name = c == 0 ? "x" : c == 1 ? "y" : "z";
            const int   i    = find(name);
            if (i < 0)
              fail(file,
                   e.line,
                   std::string("PLY element 'vertex' has no property '") + name
                     + "'");
            if (e.properties[i].is_list)
              fail(file,
                   e.line,
                   std::string("property '") + name
                     + "' of PLY element 'vertex' must not be a list");
            roles[i] = c;
          }
        else if (e.name == "face")
        {
          int i = find("vertex_indices");
          if (i < 0 || !e.properties[i].is_list)
            i = find("vertex_index");
          if (i < 0 || !e.properties[i].is_list)
            fail(file,
                 e.line,
                 "PLY element 'face' has no list property 'vertex_indices' (or "
                 "'vertex_index')");
          if (!is_integer(e.properties[i].type))
            fail(file,
                 e.line,
                 "the vertex indices of PLY faces must have an integer type");
          roles[i] = ply_face_list;
        }
        return roles;
      }



      std::string
      ply_plural(const std::string &name)
      {
        return name == "vertex" ? std::string("vertices") : name + "s";
      }



      /**
       * Read all instances of @p e. Elements other than vertex and face are
       * read and dropped, which needs the same care as the others in binary
       * files (property sizes, list lengths).
       */
      template <typename Reader>
      void
      read_ply_element(Reader &in, const PlyElement &e, MeshBuilder &out)
      {
        const std::vector<int> roles     = ply_roles(out.file, e);
        const bool             is_vertex = e.name == "vertex";
        const bool             is_face   = e.name == "face";

        read_counted(
          out.file,
          e.count,
          ply_plural(e.name),
          [&](const std::size_t k)
          {
            const unsigned int line   = in.line_of_next();
            double             xyz[3] = {0., 0., 0.};
            if (is_face)
              out.polygons.start(k, line);
            for (std::size_t i = 0; i < e.properties.size(); ++i)
            {
              const PlyProperty &p = e.properties[i];
              if (p.is_list)
              {
                const long long n
                  = in.template value<long long>(p.count_type, "a list length");
                if (n < 0)
                  fail(out.file,
                       line,
                       e.name + " " + std::to_string(k)
                         + " has a list of negative length "
                         + std::to_string(n));
                if (roles[i] == ply_face_list)
                  for (long long j = 0; j < n; ++j)
                    out.polygons.push(
                      in.template value<long long>(p.type, "a vertex index"));
                else
                  in.skip(p.type, static_cast<std::size_t>(n));
              }
              else if (roles[i] != ply_skip)
                xyz[roles[i]]
                  = in.template value<double>(p.type, "a vertex coordinate");
              else
                in.skip(p.type, 1);
            }
            if (is_vertex)
              out.add_vertex(xyz[0], xyz[1], xyz[2], line);
          });
      }
    } // namespace



    SurfaceMesh
    read_ply(const std::string &file, const std::string &text)
    {
      const char *const       end = text.data() + text.size();
      Tokenizer               in(file, text.data(), end);
      std::vector<PlyElement> elements;
      const PlyFormat         format = read_ply_header(in, elements);

      MeshBuilder out(file);
      std::size_t n_vertices = 0, n_faces = 0;
      for (const PlyElement &e : elements)
      {
        n_vertices += e.name == "vertex" ? e.count : 0;
        n_faces += e.name == "face" ? e.count : 0;
      }
      out.reserve(n_vertices, n_faces, text.size());
      if (format == PlyFormat::ascii)
      {
        PlyAsciiReader reader(in);
        for (const PlyElement &e : elements)
          read_ply_element(reader, e, out);
      }
      else
      {
        const bool   file_little = format == PlyFormat::binary_little_endian;
        BinaryReader reader(in.position(),
                            end,
                            file_little != host_is_little_endian());
        for (const PlyElement &e : elements)
          read_ply_element(reader, e, out);
      }
      return out.finish();
    }
  } // namespace surface_readers
} // namespace sulcus
