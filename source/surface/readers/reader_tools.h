// Internal to the mesh readers, not part of the library's interface
// (hence here and not under include/): what the readers of the formats share
// -- the error helpers, the line-aware tokenizer of the ASCII formats,
// endian-aware binary scalars, collecting polygons and checking and fan
// splitting them, the cell arrays of legacy VTK and VTU -- and the entry
// point of each format, one per file of this folder.

#ifndef sulcus_geometry_surface_readers_reader_tools_h
#define sulcus_geometry_surface_readers_reader_tools_h

#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/volume_mesh.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  namespace surface_readers
  {
    /* ================================================================== */
    /*  Errors                                                             */
    /* ================================================================== */

    /**
     * Thrown by the low-level readers when the input ends in the middle of
     * something. Whoever knows what was being read (see read_counted())
     * turns it into an InputError that says what was expected; read_surface()
     * catches the rest.
     */
    struct Truncated
    {
      unsigned int line;
    };



    [[noreturn]] void
    fail(const std::string &file,
         const unsigned int line,
         const std::string &message);



    /**
     * Call @p read_one(i) for i = 0, ..., @p count - 1 and report a file
     * that ends early as "expected COUNT WHAT, read I".
     */
    template <typename Function>
    void
    read_counted(const std::string &file,
                 const std::size_t  count,
                 const std::string &what,
                 Function         &&read_one)
    {
      std::size_t i = 0;
      try
      {
        for (; i < count; ++i)
          read_one(i);
      }
      catch (const Truncated &t)
      {
        fail(file,
             t.line,
             "unexpected end of file: expected " + std::to_string(count) + " "
               + what + ", read " + std::to_string(i));
      }
    }



    /* ================================================================== */
    /*  Line-aware tokenizer for the ASCII formats                         */
    /* ================================================================== */

    inline bool
    is_blank(const char c)
    {
      return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
    }



    inline char
    to_lower(const char c)
    {
      return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }



    std::string
    to_lower(std::string s);



    /** A whitespace-delimited word of the input and the line it is on. */
    struct Token
    {
      const char  *begin = nullptr;
      const char  *end   = nullptr;
      unsigned int line  = 0;

      bool
      empty() const
      {
        return begin == end;
      }

      /** Case-insensitive comparison with @p keyword. */
      bool
      is(const char *keyword) const
      {
        const std::size_t n = std::strlen(keyword);
        if (static_cast<std::size_t>(end - begin) != n)
          return false;
        for (std::size_t i = 0; i < n; ++i)
          if (to_lower(begin[i]) != to_lower(keyword[i]))
            return false;
        return true;
      }

      std::string
      str() const
      {
        return std::string(begin, end);
      }
    };



    /** @p t in quotes for a message, shortened if long (binary junk). */
    std::string
    quoted(const Token &t);



    /**
     * Splits [begin, end) into words, counting lines. Numbers are parsed in
     * place (strtod, from_chars) rather than through streams, which matters
     * for files with millions of numbers. With @p hash_comments, '#' starts
     * a comment that runs to the end of the line.
     *
     * A word must be followed by whitespace, '#', '<' or the terminating
     * NUL of a std::string, so that strtod cannot run past it; all callers
     * satisfy that.
     */
    class Tokenizer
    {
    public:
      Tokenizer(const std::string &file,
                const char        *begin,
                const char        *end,
                const unsigned int first_line    = 1,
                const bool         hash_comments = false)
          : file(file)
          , p(begin)
          , end(end)
          , current_line(first_line)
          , hash_comments(hash_comments)
      {
      }

      /** The next word, on any line; empty at the end of the input. */
      Token
      next()
      {
        skip_space(true);
        return scan();
      }

      /** The next word on the current line; empty at the end of the line. */
      Token
      next_on_line()
      {
        skip_space(false);
        if (p >= end || *p == '\n')
          return Token{p, p, current_line};
        return scan();
      }

      /** The next word, which must exist. */
      Token
      next_word()
      {
        const Token t = next();
        if (t.empty())
          throw Truncated{current_line};
        return t;
      }

      /** The next word without consuming it. */
      Token
      peek() const
      {
        Tokenizer copy = *this;
        return copy.next();
      }

      /** Skip the rest of the current line, including its end. */
      void
      skip_line()
      {
        while (p < end && *p != '\n')
          ++p;
        if (p < end)
        {
          ++p;
          ++current_line;
        }
      }

      /** Skip lines up to and including the next blank one. */
      void
      skip_block();

      bool
      at_end()
      {
        skip_space(true);
        return p >= end;
      }

      /** The line of the next word (for messages about an entity). */
      unsigned int
      line_of_next()
      {
        skip_space(true);
        return current_line;
      }

      unsigned int
      line() const
      {
        return current_line;
      }

      const char *
      position() const
      {
        return p;
      }

      /**
       * Continue at @p q, a position after the current one, counting the
       * line ends in between: after a block of binary data the next word
       * is the text that follows it (Gmsh binary sections).
       */
      void
      jump_to(const char *q)
      {
        current_line += std::count(p, q, '\n');
        p = q;
      }

      double
      number(const char *what)
      {
        return to_double(next(), what);
      }

      double
      number_on_line(const char *what)
      {
        return to_double(next_on_line(), what);
      }

      long long
      integer(const char *what)
      {
        return to_integer(next(), what);
      }

      long long
      integer_on_line(const char *what)
      {
        return to_integer(next_on_line(), what);
      }

      /** A non-negative integer such as the number of vertices. */
      std::size_t
      count(const char *what)
      {
        return to_count(next(), what);
      }

      std::size_t
      count_on_line(const char *what)
      {
        return to_count(next_on_line(), what);
      }

      double
      to_double(const Token &t, const char *what) const
      {
        if (t.empty())
          missing(t, what);
        char        *stop  = nullptr;
        const double value = std::strtod(t.begin, &stop);
        if (stop != t.end)
          fail(file,
               t.line,
               std::string("expected ") + what + ", found " + quoted(t));
        return value;
      }

      long long
      to_integer(const Token &t, const char *what) const
      {
        if (t.empty())
          missing(t, what);
        const char *first = t.begin;
        if (*first == '+' && t.end - first > 1)
          ++first;
        long long  value  = 0;
        const auto result = std::from_chars(first, t.end, value);
        if (result.ec == std::errc::result_out_of_range)
          fail(file,
               t.line,
               std::string(what) + " " + quoted(t) + " is out of range");
        if (result.ec != std::errc() || result.ptr != t.end)
          fail(file,
               t.line,
               std::string("expected ") + what + ", found " + quoted(t));
        return value;
      }

      std::size_t
      to_count(const Token &t, const char *what) const
      {
        const long long value = to_integer(t, what);
        if (value < 0)
          fail(file,
               t.line,
               std::string(what) + " is negative (" + std::to_string(value)
                 + ")");
        return static_cast<std::size_t>(value);
      }

      const std::string &file;

    private:
      void
      skip_space(const bool cross_lines)
      {
        while (p < end)
        {
          const char c = *p;
          if (c == '\n')
          {
            if (!cross_lines)
              return;
            ++current_line;
            ++p;
          }
          else if (is_blank(c))
            ++p;
          else if (c == '#' && hash_comments)
            while (p < end && *p != '\n')
              ++p;
          else
            return;
        }
      }

      Token
      scan()
      {
        Token t{p, p, current_line};
        while (p < end && *p != '\n' && !is_blank(*p)
               && !(hash_comments && *p == '#'))
          ++p;
        t.end = p;
        return t;
      }

      /**
       * A missing word: the end of the input (truncated file) or the end of
       * a line that should have had more.
       */
      [[noreturn]] void
      missing(const Token &t, const char *what) const;

      const char  *p;
      const char  *end;
      unsigned int current_line;
      bool         hash_comments;
    };



    /* ================================================================== */
    /*  Endian-aware binary scalars (PLY, STL, VTU)                        */
    /* ================================================================== */

    enum class Scalar
    {
      int8,
      uint8,
      int16,
      uint16,
      int32,
      uint32,
      int64,
      uint64,
      float32,
      float64
    };



    inline std::size_t
    size_of(const Scalar type)
    {
      switch (type)
      {
        case Scalar::int8:
        case Scalar::uint8:
          return 1;
        case Scalar::int16:
        case Scalar::uint16:
          return 2;
        case Scalar::int32:
        case Scalar::uint32:
        case Scalar::float32:
          return 4;
        default:
          return 8;
      }
    }



    inline bool
    is_integer(const Scalar type)
    {
      return type != Scalar::float32 && type != Scalar::float64;
    }



    bool
    host_is_little_endian();



    /** A @p U stored at @p p, byte-reversed if @p swap. */
    template <typename U>
    U
    load(const char *p, const bool swap)
    {
      unsigned char bytes[sizeof(U)];
      std::memcpy(bytes, p, sizeof(U));
      if (swap)
        std::reverse(bytes, bytes + sizeof(U));
      U value;
      std::memcpy(&value, bytes, sizeof(U));
      return value;
    }



    /**
     * The value of @p type stored at @p p, converted to @p T. Callers
     * exclude converting floating point data to integers.
     */
    template <typename T>
    T
    read_scalar(const char *p, const Scalar type, const bool swap)
    {
      switch (type)
      {
        case Scalar::int8:
          return static_cast<T>(load<std::int8_t>(p, swap));
        case Scalar::uint8:
          return static_cast<T>(load<std::uint8_t>(p, swap));
        case Scalar::int16:
          return static_cast<T>(load<std::int16_t>(p, swap));
        case Scalar::uint16:
          return static_cast<T>(load<std::uint16_t>(p, swap));
        case Scalar::int32:
          return static_cast<T>(load<std::int32_t>(p, swap));
        case Scalar::uint32:
          return static_cast<T>(load<std::uint32_t>(p, swap));
        case Scalar::int64:
          return static_cast<T>(load<std::int64_t>(p, swap));
        case Scalar::uint64:
          return static_cast<T>(load<std::uint64_t>(p, swap));
        case Scalar::float32:
          return static_cast<T>(load<float>(p, swap));
        default:
          return static_cast<T>(load<double>(p, swap));
      }
    }



    /** Look @p name up in a table of type names. */
    template <std::size_t N>
    bool
    find_scalar(const std::pair<const char *, Scalar> (&table)[N],
                const std::string &name,
                Scalar            &type)
    {
      for (const auto &entry : table)
        if (name == entry.first)
        {
          type = entry.second;
          return true;
        }
      return false;
    }



    /**
     * Sequential reads from a byte range. Running past the end throws
     * Truncated (line 0: binary data has no lines).
     */
    class BinaryReader
    {
    public:
      BinaryReader(const char *begin, const char *end, const bool swap)
          : p(begin)
          , end(end)
          , swap(swap)
      {
      }

      template <typename T>
      T
      value(const Scalar type, const char * /*what*/)
      {
        const std::size_t n = size_of(type);
        if (static_cast<std::size_t>(end - p) < n)
          throw Truncated{0};
        const T v = read_scalar<T>(p, type, swap);
        p += n;
        return v;
      }

      void
      skip(const Scalar type, const std::size_t n)
      {
        if (n > static_cast<std::size_t>(end - p) / size_of(type))
          throw Truncated{0};
        p += n * size_of(type);
      }

      unsigned int
      line_of_next() const
      {
        return 0;
      }

      const char *
      position() const
      {
        return p;
      }

    private:
      const char *p;
      const char *end;
      bool        swap;
    };



    /* ================================================================== */
    /*  Collecting the surface                                             */
    /* ================================================================== */

    /**
     * Polygons as the file gives them, before the index check and the fan
     * split. All formats collect them first and check at the end, because
     * some (PLY, VTU) may give faces before vertices and OBJ may refer
     * forward.
     */
    struct Polygons
    {
      std::vector<long long>    indices;
      std::vector<std::size_t>  starts;
      std::vector<std::size_t>  numbers; ///< for messages: "face 17"
      std::vector<unsigned int> lines;   ///< for messages; 0 if binary

      void
      start(const std::size_t number, const unsigned int line)
      {
        starts.push_back(indices.size());
        numbers.push_back(number);
        lines.push_back(line);
      }

      void
      push(const long long index)
      {
        indices.push_back(index);
      }

      std::size_t
      size() const
      {
        return starts.size();
      }
    };



    /**
     * Vertices and polygons of one file, and what is needed to name them in
     * messages: the kind of face ("face", "facet", "cell") and where vertex
     * numbering starts (OBJ: 1).
     */
    class MeshBuilder
    {
    public:
      MeshBuilder(const std::string &file,
                  const char        *face_name  = "face",
                  const unsigned int index_base = 0)
          : file(file)
          , face_name(face_name)
          , index_base(index_base)
      {
      }

      void
      add_vertex(const double       x,
                 const double       y,
                 const double       z,
                 const unsigned int line)
      {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
          fail(file,
               line,
               "vertex " + std::to_string(mesh.vertices.size() + index_base)
                 + " has a non-finite coordinate");
        mesh.vertices.emplace_back(x, y, z);
      }

      std::size_t
      n_vertices() const
      {
        return mesh.vertices.size();
      }

      /**
       * Reserve for the counts a header announces, but never more than the
       * @p file_size bytes could hold, so that a corrupt count cannot make
       * us allocate gigabytes before the file turns out to be short.
       */
      void
      reserve(const std::size_t n_vertices,
              const std::size_t n_polygons,
              const std::size_t file_size);

      /**
       * Check the polygons against the vertices, split them into triangle
       * fans (i0, ik, ik+1) and hand out the surface.
       */
      SurfaceMesh
      finish();

      /**
       * The same for a volume mesh whose polygons are tetrahedra: each must
       * have four vertices that exist.
       */
      TetMesh
      finish_tetrahedra();

      const std::string &file;
      const char        *face_name;
      Polygons           polygons;

    private:
      std::string
      polygon_name(const std::size_t k) const;

      unsigned int index_base;
      SurfaceMesh  mesh;
    };



    /* ================================================================== */
    /*  VTK cells (legacy and XML)                                         */
    /* ================================================================== */

    /** Cells as offsets into a connectivity array, the way VTK stores them. */
    struct CellArrays
    {
      std::vector<long long>    offsets{0}; ///< n_cells + 1, the first is 0
      std::vector<long long>    connectivity;
      std::vector<unsigned int> lines; ///< per cell; empty if unknown

      std::size_t
      n_cells() const
      {
        return offsets.size() - 1;
      }
    };



    void
    check_offsets(const std::string &file,
                  const unsigned int line,
                  const CellArrays  &c);



    /**
     * Add the triangles (5), polygons (7) and quads (9) of @p c; other cell
     * types (vertices, lines, volumes) are not part of a surface. Without
     * @p types, all cells are polygons.
     */
    void
    add_cells(MeshBuilder                  &out,
              const CellArrays             &c,
              const std::vector<long long> *types);



    /**
     * Add the tetrahedra (VTK type 10) of @p c; finish_tetrahedra() checks
     * that each has four vertices that exist.
     */
    void
    add_tetrahedra(MeshBuilder                  &out,
                   const CellArrays             &c,
                   const std::vector<long long> &types);



    /** Whether VTK cell @p types include a tetrahedron. */
    bool
    has_tetrahedra(const std::vector<long long> &types);



    /* ================================================================== */
    /*  The formats, one file each                                         */
    /* ================================================================== */

    /**
     * Read the whole content @p text of @p file (the name is for messages).
     * Defects are an InputError, or Truncated if the input ends early, which
     * read_surface() reports as an unexpected end of file.
     */
    SurfaceMesh
    read_off(const std::string &file, const std::string &text);

    SurfaceMesh
    read_ply(const std::string &file, const std::string &text);

    SurfaceMesh
    read_stl(const std::string &file, const std::string &text);

    SurfaceMesh
    read_obj(const std::string &file, const std::string &text);

    SurfaceMesh
    read_vtk(const std::string &file, const std::string &text);

    SurfaceMesh
    read_vtu(const std::string &file, const std::string &text);

    /**
     * The points, cells and cell types of a VTU file (ASCII, base64 or
     * zlib-compressed inline data), checked for consistency; read_vtu()
     * keeps the surface cells, read_vtu_tets() the tetrahedra.
     */
    void
    read_vtu_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &cells,
                  std::vector<long long> &types);

    /**
     * The points, cells and cell types of a legacy ASCII VTK file, checked
     * for consistency; read_vtk() keeps the surface cells, read_vtk_tets()
     * the tetrahedra (type 10).
     */
    void
    read_vtk_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &cells,
                  std::vector<long long> &types,
                  bool                   &unstructured);

    /* The volume mesh formats (gmsh.cc, medit_netgen.cc). */
    TetMesh
    read_msh(const std::string &file, const std::string &text);

    /** Medit (MeshVersionFormatted) or Netgen neutral, told by content. */
    TetMesh
    read_medit_or_netgen(const std::string &file, const std::string &text);

    TetMesh
    read_vtk_tets(const std::string &file, const std::string &text);

    TetMesh
    read_vtu_tets(const std::string &file, const std::string &text);
  } // namespace surface_readers
} // namespace sulcus

#endif
