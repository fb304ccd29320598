#include <sulcus/base/input_error.h>

namespace sulcus
{
  InputError::InputError(const std::string &entry_path,
                         const std::string &message)
      : std::runtime_error(message)
      , path(entry_path)
      , line_number(0)
      , text(message)
  {
  }



  InputError::InputError(const std::string &file,
                         const unsigned int line,
                         const std::string &message)
      : std::runtime_error(message)
      , file_name(file)
      , line_number(line)
      , text(message)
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
} // namespace sulcus
