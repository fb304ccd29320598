#ifndef sulcus_base_text_buffer_h
#define sulcus_base_text_buffer_h

#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace sulcus
{
  /**
   * Formatted text for large tables (vertex fields, ASCII meshes): numbers
   * are formatted by std::to_chars into a buffer that goes to the stream in
   * blocks of about 1 MB. The text is the same as the stream's own operator<<
   * in its default float format (printf's %g at the stream's precision),
   * but an ostream formats each number through the locale machinery, which
   * made writing the fields of a million-face surface cost more than
   * computing them.
   */
  class TextBuffer
  {
  public:
    explicit TextBuffer(std::ostream &out)
        : out(out)
        , precision(static_cast<int>(out.precision()))
    {
      text.reserve(block + 64);
    }

    TextBuffer(const TextBuffer &) = delete;
    TextBuffer &
    operator=(const TextBuffer &)
      = delete;

    ~TextBuffer()
    {
      flush();
    }

    TextBuffer &
    operator<<(const double x)
    {
      char       digits[64];
      const auto end = std::to_chars(digits,
                                     digits + sizeof(digits),
                                     x,
                                     std::chars_format::general,
                                     precision)
                         .ptr;
      return append(std::string_view(digits, end - digits));
    }

    TextBuffer &
    operator<<(const unsigned long long n)
    {
      char       digits[24];
      const auto end = std::to_chars(digits, digits + sizeof(digits), n).ptr;
      return append(std::string_view(digits, end - digits));
    }

    TextBuffer &
    operator<<(const unsigned int n)
    {
      return *this << static_cast<unsigned long long>(n);
    }

    TextBuffer &
    operator<<(const unsigned long n)
    {
      return *this << static_cast<unsigned long long>(n);
    }

    TextBuffer &
    operator<<(const char c)
    {
      text.push_back(c);
      return text.size() >= block ? flushed() : *this;
    }

    TextBuffer &
    operator<<(const std::string_view s)
    {
      return append(s);
    }

    TextBuffer &
    operator<<(const char *s)
    {
      return append(std::string_view(s));
    }

    TextBuffer &
    operator<<(const std::string &s)
    {
      return append(std::string_view(s));
    }

    /** Writes what is buffered to the stream. */
    void
    flush()
    {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }

  private:
    static constexpr std::size_t block = 1 << 20;

    std::ostream &out;
    const int     precision;
    std::string   text;

    TextBuffer &
    append(const std::string_view s)
    {
      text.append(s);
      return text.size() >= block ? flushed() : *this;
    }

    TextBuffer &
    flushed()
    {
      flush();
      return *this;
    }
  };
} // namespace sulcus

#endif
