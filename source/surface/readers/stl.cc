// The reader of STL surfaces, ASCII and binary.

#include "reader_tools.h"

#include <array>
#include <limits>

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      /**
       * STL repeats the vertices of every facet. Vertices with exactly equal
       * coordinates become one, numbered in the order they first appear.
       */
      class Welder
      {
      public:
        /** For about @p n_vertices distinct vertices. */
        Welder(MeshBuilder &out, const std::size_t n_vertices)
            : out(out)
        {
          std::size_t size = 16;
          while (size < 2 * n_vertices)
            size *= 2;
          slots.assign(size, empty);
          keys.reserve(n_vertices);
        }

        long long
        operator()(const double x, const double y, const double z)
        {
          const std::array<double, 3> key{{x == 0. ? 0. : x, // -0. == 0.
                                           y == 0. ? 0. : y,
                                           z == 0. ? 0. : z}};
          std::size_t                 slot = find(key);
          if (slots[slot] == empty)
          {
            if (2 * (keys.size() + 1) > slots.size())
            {
              grow();
              slot = find(key);
            }
            slots[slot] = keys.size();
            keys.push_back(key);
            out.add_vertex(x, y, z, 0);
          }
          return static_cast<long long>(slots[slot]);
        }

      private:
        /**
         * Open addressing with linear probing over an index array: far fewer
         * cache misses than a node-based std::unordered_map, which matters
         * with millions of corners.
         */
        std::size_t
        find(const std::array<double, 3> &key) const
        {
          const std::size_t mask = slots.size() - 1;
          for (std::size_t slot = hash(key) & mask;; slot = (slot + 1) & mask)
            if (slots[slot] == empty || keys[slots[slot]] == key)
              return slot;
        }

        void
        grow()
        {
          slots.assign(2 * slots.size(), empty);
          const std::size_t mask = slots.size() - 1;
          for (std::size_t i = 0; i < keys.size(); ++i)
          {
            std::size_t slot = hash(keys[i]) & mask;
            while (slots[slot] != empty)
              slot = (slot + 1) & mask;
            slots[slot] = i;
          }
        }

        /** Mix the bit patterns (splitmix64 finaliser). */
        static std::size_t
        hash(const std::array<double, 3> &key)
        {
          std::uint64_t h = 0;
          for (const double c : key)
          {
            std::uint64_t bits;
            std::memcpy(&bits, &c, sizeof(bits));
            h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
            h ^= h >> 30;
            h *= 0xbf58476d1ce4e5b9ULL;
            h ^= h >> 27;
            h *= 0x94d049bb133111ebULL;
            h ^= h >> 31;
          }
          return static_cast<std::size_t>(h);
        }

        static constexpr std::size_t empty
          = std::numeric_limits<std::size_t>::max();

        MeshBuilder                       &out;
        std::vector<std::size_t>           slots; ///< indices into keys
        std::vector<std::array<double, 3>> keys;
      };



      bool
      all_finite(const double x, const double y, const double z)
      {
        return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
      }



      SurfaceMesh
      read_stl_binary(const std::string &file, const std::string &text)
      {
        MeshBuilder       out(file, "facet");
        const bool        swap = !host_is_little_endian();
        BinaryReader      in(text.data() + 80, text.data() + text.size(), swap);
        const std::size_t n_facets = in.value<std::size_t>(Scalar::uint32, "");
        out.reserve(n_facets / 2, n_facets, text.size());
        // A closed triangle surface has about half as many vertices as faces.
        Welder weld(out, std::min(n_facets, text.size() / 50) / 2);

        read_counted(file,
                     n_facets,
                     "facets",
                     [&](const std::size_t k)
                     {
                       in.skip(Scalar::float32,
                               3); // the normal; we compute our own
                       out.polygons.start(k, 0);
                       for (unsigned int v = 0; v < 3; ++v)
                       {
                         const double x = in.value<double>(Scalar::float32, "");
                         const double y = in.value<double>(Scalar::float32, "");
                         const double z = in.value<double>(Scalar::float32, "");
                         if (!all_finite(x, y, z))
                           fail(file,
                                0,
                                "facet " + std::to_string(k)
                                  + " has a non-finite coordinate");
                         out.polygons.push(weld(x, y, z));
                       }
                       in.skip(Scalar::uint16, 1); // attribute byte count
                     });
        return out.finish();
      }



      SurfaceMesh
      read_stl_ascii(const std::string &file, const std::string &text)
      {
        Tokenizer   in(file, text.data(), text.data() + text.size());
        MeshBuilder out(file, "facet");
        Welder      weld(out, 0);

        std::size_t            facet      = 0;
        unsigned int           facet_line = 0;
        bool                   in_facet   = false;
        std::vector<long long> corners;
        const auto             facet_name
          = [&]() { return "facet " + std::to_string(facet); };

        for (Token key = in.next(); !key.empty(); key = in.next())
        {
          if (key.is("facet"))
          {
            if (in_facet)
              fail(file,
                   key.line,
                   "'facet' before the 'endfacet' of the facet at line "
                     + std::to_string(facet_line));
            in_facet   = true;
            facet_line = key.line;
            corners.clear();
            in.skip_line(); // the normal
          }
          else if (key.is("vertex"))
          {
            if (!in_facet)
              fail(file, key.line, "'vertex' outside a facet");
            const double x = in.number_on_line("a vertex coordinate");
            const double y = in.number_on_line("a vertex coordinate");
            const double z = in.number_on_line("a vertex coordinate");
            if (!all_finite(x, y, z))
              fail(file,
                   key.line,
                   facet_name() + " has a non-finite coordinate");
            corners.push_back(weld(x, y, z));
          }
          else if (key.is("endfacet"))
          {
            if (!in_facet)
              fail(file, key.line, "'endfacet' without 'facet'");
            if (corners.size() != 3)
              fail(file,
                   facet_line,
                   facet_name() + " has " + std::to_string(corners.size())
                     + " vertices; STL facets must be triangles");
            out.polygons.start(facet, facet_line);
            for (const long long c : corners)
              out.polygons.push(c);
            in_facet = false;
            ++facet;
          }
          else if (key.is("outer") || key.is("endloop") || key.is("solid")
                   || key.is("endsolid"))
          {
            if (in_facet && (key.is("solid") || key.is("endsolid")))
              fail(file,
                   key.line,
                   "'" + key.str() + "' inside the facet at line "
                     + std::to_string(facet_line));
            in.skip_line(); // "loop", or the name of the solid
          }
          else
            fail(file,
                 key.line,
                 "unexpected " + quoted(key)
                   + " in ASCII STL (expected facet, outer loop, vertex, "
                     "endloop, endfacet or endsolid)");
        }
        if (in_facet)
          fail(file,
               in.line(),
               "unexpected end of file in the facet at line "
                 + std::to_string(facet_line));
        if (facet == 0)
        {
          // Most often a binary STL whose header begins with "solid" and
          // whose size does not match its facet count.
          std::string binary;
          if (text.size() >= 84)
            binary
              = "; as a binary STL, its " + std::to_string(text.size())
                + " bytes do not match the 84 + 50 * "
                + std::to_string(read_scalar<std::uint64_t>(
                  text.data() + 80, Scalar::uint32, !host_is_little_endian()))
                + " bytes of its facet count";
          fail(file,
               0,
               "no facets: the file begins with 'solid' but has no "
               "'facet' block"
                 + binary);
        }
        return out.finish();
      }
    } // namespace



    /**
     * A binary STL may begin with "solid" too, so the size decides: binary
     * if it is exactly 84 + 50 * (the facet count at byte 80).
     */
    SurfaceMesh
    read_stl(const std::string &file, const std::string &text)
    {
      if (text.size() >= 84)
      {
        const std::uint64_t n
          = read_scalar<std::uint64_t>(text.data() + 80,
                                       Scalar::uint32,
                                       !host_is_little_endian());
        if (text.size() == 84 + 50 * n)
          return read_stl_binary(file, text);
      }
      Tokenizer   probe(file, text.data(), text.data() + text.size());
      const Token first = probe.next();
      if (!first.is("solid"))
        fail(file,
             0,
             "not an STL file: an ASCII STL begins with 'solid', and a binary "
             "one has "
             "84 + 50 * (facet count) bytes (this one has "
               + std::to_string(text.size()) + ")");
      return read_stl_ascii(file, text);
    }
  } // namespace surface_readers
} // namespace sulcus
