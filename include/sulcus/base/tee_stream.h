#ifndef sulcus_base_tee_stream_h
#define sulcus_base_tee_stream_h

#include <fstream>
#include <ostream>
#include <streambuf>
#include <string>

namespace sulcus
{
  /**
   * An output stream that writes to the screen and to a log file at once,
   * so that log.txt holds exactly what the user saw.
   */
  class TeeStream : public std::ostream
  {
  public:
    /** Write to @p screen, and to @p filename once open_file() is called. */
    explicit TeeStream(std::ostream &screen);

    /**
     * Start copying to @p filename (truncated, or appended to when
     * @p append: a resumed run keeps the log of the run it continues).
     */
    void
    open_file(const std::string &filename, bool append = false);

  private:
    class Buffer : public std::streambuf
    {
    public:
      Buffer(std::streambuf *a, std::streambuf *b);
      std::streambuf *second;

    protected:
      int
      overflow(int c) override;
      int
      sync() override;
      std::streamsize
      xsputn(const char *s, std::streamsize n) override;

    private:
      std::streambuf *first;
    };

    std::ofstream file;
    Buffer        buffer;
  };
} // namespace sulcus

#endif
