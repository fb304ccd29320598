#ifndef sulcus_base_command_line_h
#define sulcus_base_command_line_h

#include <map>
#include <set>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * Options and positional arguments of a subcommand, checked against the
   * options it knows: an unknown option, a missing value or a value that is
   * not a number in range is an InputError located at "<command line>", so
   * that it gives the same one-line error and exit code 2 as a bad file.
   */
  class CommandLine
  {
  public:
    /**
     * @p flags take no value (--json), @p valued take one (--out FILE).
     */
    CommandLine(const std::vector<std::string> &args,
                const std::set<std::string>    &flags,
                const std::set<std::string>    &valued);

    const std::vector<std::string> &
    positional() const
    {
      return arguments;
    }

    bool
    has(const std::string &option) const;

    std::string
    value(const std::string &option, const std::string &fallback) const;

    /** The option's value as a number in [lo, hi]. */
    double
    number(const std::string &option,
           double             fallback,
           double             lo,
           double             hi) const;

    /** The option's value as a whole number in [lo, hi]. */
    unsigned int
    integer(const std::string &option,
            unsigned int       fallback,
            unsigned int       lo,
            unsigned int       hi) const;

    /** Requires exactly @p n positional arguments, named in @p usage. */
    void
    expect_positional(unsigned int n, const std::string &usage) const;

  private:
    std::vector<std::string>           arguments;
    std::map<std::string, std::string> options;
  };
} // namespace sulcus

#endif
