#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <sulcus/base/parameter_reader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace sulcus
{
  namespace
  {
    /**
     * The first comma-separated number of @p value that strtod() reads in
     * full but reports out of range, or "".
     */
    std::string
    out_of_double_range(const std::string &value)
    {
      std::istringstream items(value);
      for (std::string item; std::getline(items, item, ',');)
      {
        item      = dealii::Utilities::trim(item);
        errno     = 0;
        char *end = nullptr;
        std::strtod(item.c_str(), &end);
        if (end != item.c_str() && *end == '\0' && errno == ERANGE)
          return item;
      }
      return "";
    }


    /** "A/B/C" from a subsection stack and an entry name. */
    std::string
    join_path(const std::vector<std::string> &stack, const std::string &name)
    {
      std::string path;
      for (const auto &s : stack)
        path += s + "/";
      return path + name;
    }

    /** The message of a deal.II exception without the source location. */
    std::string
    short_info(const dealii::ExceptionBase &e)
    {
      std::ostringstream s;
      e.print_info(s);
      std::string text = s.str();
      // Collapse the indentation and line breaks of deal.II's messages.
      std::string compact;
      for (const char c : text)
        if (!(c == ' ' && (compact.empty() || compact.back() == ' ')))
          compact += (c == '\n' ? ' ' : c);
      text = dealii::Utilities::trim(compact);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
      return text;
    }
  } // namespace



  ParameterReader::ParameterReader(dealii::ParameterHandler &prm)
      : prm(prm)
  {
  }



  void
  ParameterReader::read_file(const std::string &filename)
  {
    std::ifstream in(filename);
    if (!in)
      throw InputError(filename, 0, "cannot open the parameter file");
    std::ostringstream text;
    text << in.rdbuf();
    read_string(text.str(), filename);
  }



  void
  ParameterReader::read_string(const std::string &text, const std::string &name)
  {
    file = name;
    entry_lines.clear();

    std::vector<std::string>  stack;
    std::vector<unsigned int> stack_lines;
    std::istringstream        in(text);
    std::string               raw;
    unsigned int              line_no = 0;

    auto fail = [&](const unsigned int line, const std::string &what)
    {
      // Leave the handler at the top level whatever happened.
      for (std::size_t i = 0; i < stack.size(); ++i)
        prm.leave_subsection();
      stack.clear();
      throw InputError(file, line, what);
    };

    while (std::getline(in, raw))
    {
      ++line_no;
      const unsigned int first_line = line_no;
      std::string        line       = raw;
      // Continuation lines end in a backslash.
      while (!line.empty() && line.back() == '\\')
      {
        line.pop_back();
        std::string next;
        if (!std::getline(in, next))
          fail(first_line, "the file ends after a line continuation '\\'");
        ++line_no;
        line += next;
      }
      // Strip comments; '\#' stands for a literal '#'.
      std::string stripped;
      for (std::size_t i = 0; i < line.size(); ++i)
      {
        if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '#')
        {
          stripped += '#';
          ++i;
        }
        else if (line[i] == '#')
          break;
        else
          stripped += line[i];
      }
      stripped = dealii::Utilities::trim(stripped);
      if (stripped.empty())
        continue;

      std::istringstream words(stripped);
      std::string        keyword;
      words >> keyword;
      std::string rest;
      std::getline(words, rest);
      rest = dealii::Utilities::trim(rest);

      if (keyword == "subsection")
      {
        if (rest.empty())
          fail(first_line, "'subsection' without a name");
        if (!prm.subsection_path_exists({rest}))
        {
          const auto to = moved.find(join_path(stack, rest));
          if (to != moved.end())
            fail(first_line,
                 "subsection '" + to->first
                   + "' has moved: its entries are now in subsection '"
                   + to->second + "'");
          fail(first_line,
               "unknown subsection '" + join_path(stack, rest)
                 + "' (sulcus --print-parameters lists all)");
        }
        prm.enter_subsection(rest);
        stack.push_back(rest);
        stack_lines.push_back(first_line);
      }
      else if (keyword == "end")
      {
        if (!rest.empty())
          fail(first_line, "unexpected text after 'end': " + rest);
        if (stack.empty())
          fail(first_line, "'end' without a matching 'subsection'");
        prm.leave_subsection();
        stack.pop_back();
        stack_lines.pop_back();
      }
      else if (keyword == "set")
      {
        const auto eq = rest.find('=');
        if (eq == std::string::npos)
          fail(first_line, "expected 'set NAME = VALUE', found no '='");
        const std::string entry = dealii::Utilities::trim(rest.substr(0, eq));
        const std::string value = dealii::Utilities::trim(rest.substr(eq + 1));
        if (entry.empty())
          fail(first_line, "'set' without an entry name");
        const std::string path = join_path(stack, entry);
        if (prm.subsection_path_exists({entry}))
          fail(first_line, "'" + path + "' is a subsection, not an entry");
        const auto previous = entry_lines.find(path);
        if (previous != entry_lines.end())
          fail(first_line,
               "entry '" + path + "' is set twice (first at line "
                 + std::to_string(previous->second) + ")");
        try
        {
          prm.set(entry, value);
        }
        catch (const dealii::ParameterHandler::ExcEntryUndeclared &)
        {
          const auto to = moved.find(path);
          if (to != moved.end())
            fail(first_line,
                 "entry '" + path + "' has moved to '" + to->second + "'");
          fail(first_line,
               "unknown entry '" + path
                 + "' (sulcus --print-parameters lists all)");
        }
        catch (const dealii::ExceptionBase &e)
        {
          fail(first_line,
               "invalid value for '" + path + "': " + short_info(e));
        }
        // Patterns::Double accepts numbers that strtod() then reports out
        // of range (1e-320): such a value, alone or in a list, would fail
        // only when read.
        if (const std::string bad = out_of_double_range(value); !bad.empty())
          fail(first_line,
               "invalid value for '" + path + "': " + bad
                 + " is out of the range of double precision numbers "
                   "(2.2e-308 to 1.8e308 in magnitude)");
        entry_lines[path] = first_line;
      }
      else if (keyword == "include")
        fail(first_line, "'include' is not supported; use one file");
      else
        fail(first_line,
             "cannot read this line: expected 'set', 'subsection' or "
             "'end', found '"
               + keyword + "'");
    }

    if (!stack.empty())
    {
      const unsigned int open_line = stack_lines.back();
      const std::string  open_name = stack.back();
      fail(open_line,
           "subsection '" + open_name
             + "' is never closed with 'end' (file ends at line "
             + std::to_string(line_no) + ")");
    }
  }



  unsigned int
  ParameterReader::line_of(const std::string &entry_path) const
  {
    const auto p = entry_lines.find(entry_path);
    return p == entry_lines.end() ? 0 : p->second;
  }



  InputError
  ParameterReader::locate(const InputError &error) const
  {
    if (!error.file().empty() || error.entry_path().empty())
      return error;
    const unsigned int line = line_of(error.entry_path());
    return InputError(file,
                      line,
                      (line == 0 ? "(default of '" + error.entry_path() + "') "
                                 : std::string())
                        + error.message());
  }



  void
  ParameterReader::add_moved(const std::string &old_path,
                             const std::string &new_path)
  {
    moved[old_path] = new_path;
  }



  const std::string &
  ParameterReader::file_name() const
  {
    return file;
  }
} // namespace sulcus
