#include <sulcus/base/record_file.h>

#include <stdexcept>

namespace sulcus
{
  void
  open_record_file(std::ofstream     &out,
                   const std::string &filename,
                   const std::string &header,
                   const bool         resumed)
  {
    out.open(filename, resumed ? std::ios::app : std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot write " + filename);
    if (!resumed)
      out << header << std::endl;
  }
} // namespace sulcus
