// The XML and encoding helpers of the VTU and GIfTI readers.

#include "xml_tools.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>

#include "tokenizer.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      bool
      is_space(const char c)
      {
        return std::isspace(static_cast<unsigned char>(c)) != 0;
      }
    } // namespace



    unsigned int
    line_of(const std::string &text, const std::size_t position)
    {
      const std::size_t end = std::min(position, text.size());
      return 1
             + static_cast<unsigned int>(
               std::count(text.begin(), text.begin() + end, '\n'));
    }



    XmlTag
    find_tag(const std::string &file,
             const std::string &text,
             const std::string &name,
             const std::size_t  from,
             const std::size_t  to)
    {
      XmlTag      tag;
      std::size_t p = from;
      for (;;)
      {
        p = text.find("<" + name, p);
        if (p == std::string::npos || p >= to)
          return tag;
        const std::size_t after = p + 1 + name.size();
        if (after < text.size()
            && (is_space(text[after]) || text[after] == '>'
                || text[after] == '/'))
          break;
        p = after;
      }

      tag.begin         = p;
      std::size_t i     = p + 1 + name.size();
      const auto  error = [&]()
      { fail(file, line_of(text, p), "malformed XML tag <" + name + ">"); };
      const auto skip_space = [&]()
      {
        while (i < text.size() && is_space(text[i]))
          ++i;
      };
      for (;;)
      {
        skip_space();
        if (i >= text.size())
          error();
        if (text[i] == '>' || text.compare(i, 2, "/>") == 0)
        {
          tag.self_closing = text[i] == '/';
          tag.content      = i + (tag.self_closing ? 2 : 1);
          return tag;
        }
        const std::size_t name_begin = i;
        while (i < text.size() && text[i] != '=' && text[i] != '>'
               && !is_space(text[i]))
          ++i;
        const std::string attribute = text.substr(name_begin, i - name_begin);
        skip_space();
        if (i >= text.size() || text[i] != '=')
          error();
        ++i;
        skip_space();
        if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
          error();
        const std::size_t close = text.find(text[i], i + 1);
        if (close == std::string::npos)
          error();
        tag.attributes[attribute] = text.substr(i + 1, close - i - 1);
        i                         = close + 1;
      }
    }



    std::size_t
    count_attribute(const std::string &file,
                    const std::string &text,
                    const XmlTag      &tag,
                    const std::string &name,
                    const std::string &what)
    {
      const std::string value = tag.attribute(name);
      std::size_t       n     = 0;
      const auto        r
        = std::from_chars(value.data(), value.data() + value.size(), n);
      if (value.empty() || r.ec != std::errc()
          || r.ptr != value.data() + value.size())
        fail(file,
             line_of(text, tag.begin),
             what + " needs a non-negative integer " + name + ", found '"
               + value + "'");
      return n;
    }



    std::size_t
    element_end(const std::string &file,
                const std::string &text,
                const std::string &name,
                const XmlTag      &tag)
    {
      if (tag.self_closing)
        return tag.content;
      const std::size_t end = text.find("</" + name + ">", tag.content);
      if (end == std::string::npos)
        fail(file,
             line_of(text, tag.begin),
             "<" + name + "> has no </" + name + ">");
      return end;
    }



    bool
    decode_base64(const char *begin, const char *end, std::string &bytes)
    {
      static const std::array<signed char, 256> table = []()
      {
        std::array<signed char, 256> t{};
        t.fill(-1);
        const char *alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrs"
                               "tuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i)
          t[static_cast<unsigned char>(alphabet[i])]
            = static_cast<signed char>(i);
        return t;
      }();

      bytes.clear();
      bytes.reserve((end - begin) / 4 * 3 + 3);
      std::uint32_t buffer = 0;
      int           bits   = 0;
      for (const char *p = begin; p < end; ++p)
      {
        const unsigned char c = static_cast<unsigned char>(*p);
        if (std::isspace(c))
          continue;
        if (c == '=')
        {
          buffer = 0;
          bits   = 0;
          continue;
        }
        if (table[c] < 0)
          return false;
        buffer = (buffer << 6) | static_cast<std::uint32_t>(table[c]);
        bits += 6;
        if (bits >= 8)
        {
          bits -= 8;
          bytes.push_back(static_cast<char>((buffer >> bits) & 0xFF));
        }
      }
      return true;
    }



    bool
    inflate_exactly(const std::string &compressed,
                    const std::size_t  size,
                    std::string       &bytes)
    {
      // zlib cannot expand by more than about 1032:1; a larger claim is a
      // corrupt header, not a reason to allocate.
      if (size / 1100 > compressed.size())
        return false;
      bytes.assign(size, '\0');
      z_stream stream{};
      // 15 + 32: the largest window, zlib or gzip header detected.
      if (inflateInit2(&stream, 15 + 32) != Z_OK)
        return false;
      stream.next_in
        = reinterpret_cast<Bytef *>(const_cast<char *>(compressed.data()));
      stream.avail_in   = static_cast<uInt>(compressed.size());
      stream.next_out   = reinterpret_cast<Bytef *>(bytes.data());
      stream.avail_out  = static_cast<uInt>(size);
      const int  status = inflate(&stream, Z_FINISH);
      const bool whole  = status == Z_STREAM_END && stream.total_out == size;
      inflateEnd(&stream);
      return whole;
    }
  } // namespace surface_readers
} // namespace sulcus
