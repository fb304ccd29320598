#include <sulcus/base/checkpoint_record.h>
#include <sulcus/base/input_error.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace sulcus
{
  namespace
  {
    std::string
    exact(const double value)
    {
      std::ostringstream out;
      out.precision(std::numeric_limits<double>::max_digits10);
      out << value;
      return out.str();
    }
  } // namespace



  void
  CheckpointRecord::set(const std::string &key, const double value)
  {
    values[key] = exact(value);
  }



  void
  CheckpointRecord::set(const std::string &key, const std::vector<double> &list)
  {
    std::string line = std::to_string(list.size());
    for (const double x : list)
      line += ' ' + exact(x);
    values[key] = line;
  }



  void
  CheckpointRecord::set_text(const std::string &key, const std::string &value)
  {
    if (value.find('\n') != std::string::npos)
      throw std::logic_error("a checkpoint text holds one line: " + key);
    values[key] = value;
  }



  bool
  CheckpointRecord::has(const std::string &key) const
  {
    return values.count(key) > 0;
  }



  const std::string &
  CheckpointRecord::entry(const std::string &key) const
  {
    const auto found = values.find(key);
    if (found == values.end())
      throw InputError(source,
                       0,
                       "the checkpoint has no entry '" + key
                         + "' (written by another version of sulcus, or "
                           "for another kind of run)");
    return found->second;
  }



  double
  CheckpointRecord::number(const std::string &key) const
  {
    const std::string &text = entry(key);
    char              *end  = nullptr;
    const double       x    = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0')
      throw InputError(source,
                       0,
                       "the checkpoint entry '" + key + "' is not a number: '"
                         + text + "'");
    return x;
  }



  unsigned int
  CheckpointRecord::count(const std::string &key) const
  {
    const double x = number(key);
    if (!(x >= 0.) || x != std::floor(x) || x > 4294967295.)
      throw InputError(
        source, 0, "the checkpoint entry '" + key + "' is not a whole number");
    return static_cast<unsigned int>(x);
  }



  std::vector<double>
  CheckpointRecord::numbers(const std::string &key) const
  {
    std::istringstream  in(entry(key));
    std::size_t         n = 0;
    std::vector<double> list;
    std::string         word;
    if (in >> n)
      while (list.size() < n && in >> word)
      {
        char        *end = nullptr;
        const double x   = std::strtod(word.c_str(), &end);
        if (*end != '\0')
          break;
        list.push_back(x);
      }
    if (list.size() != n || (in >> word))
      throw InputError(source,
                       0,
                       "the checkpoint entry '" + key
                         + "' is not a count followed by that many numbers");
    return list;
  }



  std::string
  CheckpointRecord::text(const std::string &key) const
  {
    return entry(key);
  }



  void
  CheckpointRecord::write(const std::string &filename) const
  {
    std::ofstream out(filename);
    for (const auto &[key, value] : values)
      out << key << " = " << value << '\n';
    out.close();
    if (!out)
      throw std::runtime_error("cannot write " + filename);
  }



  CheckpointRecord
  CheckpointRecord::read(const std::string &filename)
  {
    std::ifstream in(filename);
    if (!in)
      throw InputError(filename, 0, "cannot read the checkpoint record");
    CheckpointRecord record;
    record.source = filename;
    std::string  line;
    unsigned int number = 0;
    while (std::getline(in, line))
    {
      ++number;
      const auto equals = line.find(" = ");
      if (equals == std::string::npos || equals == 0)
        throw InputError(filename, number, "not a 'key = value' line");
      record.values[line.substr(0, equals)] = line.substr(equals + 3);
    }
    return record;
  }
} // namespace sulcus
