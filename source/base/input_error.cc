#include <sulcus/base/input_error.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace sulcus
{
  namespace
  {
    /**
     * @p message with its control characters escaped (\n, \xHH): a message
     * that quotes a damaged file (an attribute with a line break in it, a
     * binary header) must still be one line.
     */
    std::string
    one_line(const std::string &message)
    {
      std::string line;
      for (const char c : message)
      {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
          line += "\\n";
        else if (c == '\t')
          line += "\\t";
        else if (u < 0x20 || u == 0x7f)
        {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\x%02x", u);
          line += escaped;
        }
        else
          line += c;
      }
      return line;
    }
  } // namespace



  InputError::InputError(const std::string &entry_path,
                         const std::string &message)
      : std::runtime_error(one_line(message))
      , path(entry_path)
      , line_number(0)
      , text(one_line(message))
  {
  }



  InputError::InputError(const std::string &file,
                         const unsigned int line,
                         const std::string &message)
      : std::runtime_error(one_line(message))
      , file_name(file)
      , line_number(line)
      , text(one_line(message))
  {
  }



  const std::string &
  InputError::entry_path() const
  {
    return path;
  }



  const std::string &
  InputError::file() const
  {
    return file_name;
  }



  unsigned int
  InputError::line() const
  {
    return line_number;
  }



  const std::string &
  InputError::message() const
  {
    return text;
  }



  std::string
  InputError::located_message() const
  {
    std::string where = file_name.empty() ? std::string("<input>") : file_name;
    if (line_number > 0)
      where += ":" + std::to_string(line_number);
    return where + ": " + text;
  }



  NumericalFailure::NumericalFailure(const std::string &message)
      : std::runtime_error(message)
  {
  }


  std::string
  expand_variables(const std::string &text, const std::string &entry)
  {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
      if (text[i] != '$')
      {
        out += text[i];
        continue;
      }
      std::size_t begin = i + 1, end;
      if (begin < text.size() && text[begin] == '{')
      {
        end = text.find('}', begin);
        if (end == std::string::npos)
          throw InputError(entry, "unclosed ${ in '" + text + "'");
        ++begin;
        i = end;
      }
      else
      {
        end = begin;
        while (end < text.size()
               && (std::isalnum(static_cast<unsigned char>(text[end]))
                   || text[end] == '_'))
          ++end;
        i = end - 1;
      }
      const std::string name  = text.substr(begin, end - begin);
      const char       *value = std::getenv(name.c_str());
      if (name.empty() || value == nullptr)
        throw InputError(entry,
                         "the environment variable '" + name + "' used in '"
                           + text + "' is not set");
      out += value;
    }
    return out;
  }
} // namespace sulcus
