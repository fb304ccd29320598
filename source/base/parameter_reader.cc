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


    /** The first word of a line and the rest, trimmed. */
    std::pair<std::string, std::string>
    split_keyword(const std::string &text)
    {
      std::istringstream words(text);
      std::string        keyword, rest;
      words >> keyword;
      std::getline(words, rest);
      return {keyword, dealii::Utilities::trim(rest)};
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
    blocks.clear();

    // The logical lines: continuations joined, comments stripped ('\#'
    // stands for a literal '#'), empty lines dropped.
    std::vector<Line>  lines;
    std::istringstream in(text);
    std::string        raw;
    unsigned int       line_no = 0;
    while (std::getline(in, raw))
    {
      ++line_no;
      const unsigned int first_line = line_no;
      std::string        line       = raw;
      while (!line.empty() && line.back() == '\\')
      {
        line.pop_back();
        std::string next;
        if (!std::getline(in, next))
          throw InputError(file,
                           first_line,
                           "the file ends after a line continuation '\\'");
        ++line_no;
        line += next;
      }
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
      if (!stripped.empty())
        lines.push_back({first_line, stripped});
    }
    apply(lines, line_no, false);
  }



  const std::vector<ParameterReader::StageBlock> &
  ParameterReader::stage_blocks() const
  {
    return blocks;
  }



  std::vector<std::pair<std::string, unsigned int>>
  ParameterReader::apply_stage_block(const StageBlock &block)
  {
    return apply(block.lines, block.end_line, true);
  }



  std::vector<std::pair<std::string, unsigned int>>
  ParameterReader::apply(const std::vector<Line> &lines,
                         const unsigned int       last_line,
                         const bool               block)
  {
    std::vector<std::string>                          stack;
    std::vector<unsigned int>                         stack_lines;
    std::vector<std::pair<std::string, unsigned int>> set_here;
    std::map<std::string, unsigned int>               lines_here;

    auto fail = [&](const unsigned int line, const std::string &what)
    {
      // Leave the handler at the top level whatever happened.
      for (std::size_t i = 0; i < stack.size(); ++i)
        prm.leave_subsection();
      stack.clear();
      throw InputError(file, line, what);
    };

    for (std::size_t l = 0; l < lines.size(); ++l)
    {
      const unsigned int first_line = lines[l].number;
      const auto [keyword, rest]    = split_keyword(lines[l].text);

      if (keyword == "subsection" && stack.empty()
          && rest.rfind("Stage ", 0) == 0)
      {
        // A later stage's block: kept whole, read by apply_stage_block().
        const std::string number = dealii::Utilities::trim(rest.substr(6));
        if (block)
          fail(first_line,
               "'subsection " + rest
                 + "' inside a stage block: stage blocks do not nest");
        if (number.empty()
            || number.find_first_not_of("0123456789") != std::string::npos
            || number.size() > 3)
          fail(first_line,
               "'subsection " + rest
                 + "': a stage block is 'subsection Stage N', N = 2, 3, ...");
        StageBlock stage;
        stage.number = std::stoi(number);
        stage.line   = first_line;
        const unsigned int expected
          = blocks.empty() ? 2 : blocks.back().number + 1;
        if (stage.number != expected)
          fail(first_line,
               stage.number == 1
                 ? "'subsection Stage 1': stage 1 is the top level of the "
                   "file; the blocks of later stages are numbered from 2"
                 : "stage blocks are numbered 2, 3, ... in order: expected "
                   "'subsection Stage "
                     + std::to_string(expected) + "', found '" + rest + "'");
        unsigned int depth = 1;
        for (++l; l < lines.size(); ++l)
        {
          const auto [word, after] = split_keyword(lines[l].text);
          if (word == "subsection")
            ++depth;
          else if (word == "end" && after.empty() && --depth == 0)
          {
            stage.end_line = lines[l].number;
            break;
          }
          stage.lines.push_back(lines[l]);
        }
        if (depth != 0)
          fail(first_line,
               "subsection 'Stage " + number
                 + "' is never closed with 'end' (file ends at line "
                 + std::to_string(last_line) + ")");
        blocks.push_back(std::move(stage));
      }
      else if (keyword == "subsection")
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
        // In a stage block the entries of its top level are the stage's.
        const bool in_stage = block && stack.empty();
        if (in_stage)
        {
          prm.enter_subsection("Stage");
          stack.push_back("Stage");
          stack_lines.push_back(first_line);
        }
        const std::string path = join_path(stack, entry);
        if (prm.subsection_path_exists({entry}))
          fail(first_line, "'" + path + "' is a subsection, not an entry");
        const auto &seen     = block ? lines_here : entry_lines;
        const auto  previous = seen.find(path);
        if (previous != seen.end())
          fail(first_line,
               "entry '" + path + "' is set twice (first at line "
                 + std::to_string(previous->second) + ")");
        try
        {
          prm.set(entry, value);
        }
        catch (const dealii::ParameterHandler::ExcEntryUndeclared &)
        {
          if (in_stage)
          {
            // An entry of the file's top level, which a stage cannot set.
            prm.leave_subsection();
            stack.clear();
            stack_lines.clear();
            bool top_level = true;
            try
            {
              prm.get(entry);
            }
            catch (const dealii::ExceptionBase &)
            {
              top_level = false;
            }
            if (top_level)
              fail(first_line,
                   "'" + entry
                     + "' belongs to the whole run: set it at the top "
                       "level of the file, not in a stage block");
            prm.enter_subsection("Stage");
            stack.push_back("Stage");
            stack_lines.push_back(first_line);
          }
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
        lines_here[path]  = first_line;
        set_here.emplace_back(path, first_line);
        if (in_stage)
        {
          prm.leave_subsection();
          stack.pop_back();
          stack_lines.pop_back();
        }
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
           "subsection '" + open_name + "' is never closed with 'end' ("
             + (block ? "the stage block ends at line " : "file ends at line ")
             + std::to_string(last_line) + ")");
    }
    return set_here;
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
