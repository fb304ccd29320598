#include <sulcus/base/tee_stream.h>

namespace sulcus
{
  TeeStream::Buffer::Buffer(std::streambuf *a, std::streambuf *b)
      : second(b)
      , first(a)
  {
  }



  int
  TeeStream::Buffer::overflow(const int c)
  {
    if (c == traits_type::eof())
      return traits_type::not_eof(c);
    const auto ch = traits_type::to_char_type(c);
    first->sputc(ch);
    if (second != nullptr)
      second->sputc(ch);
    return c;
  }



  std::streamsize
  TeeStream::Buffer::xsputn(const char *s, const std::streamsize n)
  {
    first->sputn(s, n);
    if (second != nullptr)
      second->sputn(s, n);
    return n;
  }



  int
  TeeStream::Buffer::sync()
  {
    first->pubsync();
    if (second != nullptr)
      second->pubsync();
    return 0;
  }



  TeeStream::TeeStream(std::ostream &screen)
      : std::ostream(nullptr)
      , buffer(screen.rdbuf(), nullptr)
  {
    rdbuf(&buffer);
  }



  void
  TeeStream::open_file(const std::string &filename, const bool append)
  {
    file.open(filename, append ? std::ios::app : std::ios::trunc);
    buffer.second = file ? file.rdbuf() : nullptr;
  }
} // namespace sulcus
