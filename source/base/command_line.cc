#include <sulcus/base/command_line.h>
#include <sulcus/base/input_error.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sulcus
{
  namespace
  {
    std::string
    short_number(const double x)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%g", x);
      return buffer;
    }

    InputError
    command_line_error(const std::string &message)
    {
      return InputError("<command line>", 0, message);
    }
  } // namespace



  CommandLine::CommandLine(const std::vector<std::string> &args,
                           const std::set<std::string>    &flags,
                           const std::set<std::string>    &valued)
  {
    for (std::size_t i = 0; i < args.size(); ++i)
    {
      const std::string &a = args[i];
      if (a.size() < 2 || a.compare(0, 2, "--") != 0)
      {
        arguments.push_back(a);
        continue;
      }
      if (options.count(a))
        throw command_line_error("option " + a + " given twice");
      if (flags.count(a))
        options[a] = "";
      else if (valued.count(a))
      {
        if (i + 1 >= args.size())
          throw command_line_error("option " + a + " needs a value");
        options[a] = args[++i];
      }
      else
      {
        std::string known;
        for (const auto &s : {flags, valued})
          for (const auto &o : s)
            known += " " + o;
        throw command_line_error("unknown option '" + a + "' (known:" + known
                                 + ")");
      }
    }
  }



  bool
  CommandLine::has(const std::string &option) const
  {
    return options.count(option) > 0;
  }



  std::string
  CommandLine::value(const std::string &option,
                     const std::string &fallback) const
  {
    const auto it = options.find(option);
    return it == options.end() ? fallback : it->second;
  }



  double
  CommandLine::number(const std::string &option,
                      const double       fallback,
                      const double       lo,
                      const double       hi) const
  {
    if (!has(option))
      return fallback;
    const std::string &text = options.at(option);
    char              *end  = nullptr;
    const double       x    = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi)
      throw command_line_error("option " + option + " needs a number in ["
                               + short_number(lo) + ", " + short_number(hi)
                               + "], not '" + text + "'");
    return x;
  }



  unsigned int
  CommandLine::integer(const std::string &option,
                       const unsigned int fallback,
                       const unsigned int lo,
                       const unsigned int hi) const
  {
    if (!has(option))
      return fallback;
    const std::string &text = options.at(option);
    char              *end  = nullptr;
    const long         x    = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || x < long(lo) || x > long(hi))
      throw command_line_error("option " + option + " needs a whole number in ["
                               + std::to_string(lo) + ", " + std::to_string(hi)
                               + "], not '" + text + "'");
    return x;
  }



  void
  CommandLine::expect_positional(const unsigned int n,
                                 const std::string &usage) const
  {
    if (arguments.size() != n)
      throw command_line_error(
        "expected " + std::to_string(n) + " argument(s), got "
        + std::to_string(arguments.size()) + "; usage: " + usage);
  }
} // namespace sulcus
