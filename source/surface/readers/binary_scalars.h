// Internal to the mesh readers: endian-aware binary scalars (PLY, STL,
// VTU).

#ifndef sulcus_surface_readers_binary_scalars_h
#define sulcus_surface_readers_binary_scalars_h

#include "tokenizer.h"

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
  } // namespace surface_readers
} // namespace sulcus

#endif
