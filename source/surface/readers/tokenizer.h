// Internal to the mesh readers: the error helpers and the line-aware
// tokenizer of the ASCII formats.

#ifndef sulcus_surface_readers_tokenizer_h
#define sulcus_surface_readers_tokenizer_h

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
        // from_chars is several times faster than strtod; whatever it does
        // not take whole (a leading '+', hexadecimal, out of range) goes to
        // strtod, so the values and messages are strtod's.
        double fast = 0;
        if (const auto [end, error] = std::from_chars(t.begin, t.end, fast);
            error == std::errc() && end == t.end)
          return fast;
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
  } // namespace surface_readers
} // namespace sulcus

#endif
