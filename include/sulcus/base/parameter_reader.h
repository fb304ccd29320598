#ifndef sulcus_base_parameter_reader_h
#define sulcus_base_parameter_reader_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/input_error.h>

#include <map>
#include <string>

namespace sulcus
{
  /**
   * Reads a parameter file into a dealii::ParameterHandler whose entries
   * have all been declared beforehand, line by line, so that every problem
   * is reported as `FILE:LINE: what is wrong`: unknown subsections and
   * entries, values that do not match their pattern, unbalanced
   * `subsection`/`end`, entries set twice. It remembers the line of every
   * entry it set, so that checks done later by the classes that parse the
   * values (an expression that does not parse, an impossible combination)
   * can point at the right line through locate().
   *
   * We do not use ParameterHandler::parse_input() because its exceptions
   * carry the line only inside a multi-line message; reading the file
   * ourselves and calling ParameterHandler::set() gives the same result with
   * messages we control.
   */
  class ParameterReader
  {
  public:
    explicit ParameterReader(dealii::ParameterHandler &prm);

    /**
     * Read @p filename. Throws InputError (with file and line) on the first
     * problem.
     */
    void
    read_file(const std::string &filename);

    /**
     * Read parameters from a string (used by tests); @p name stands for the
     * file name in messages.
     */
    void
    read_string(const std::string &text, const std::string &name);

    /**
     * Line at which the entry "Sub/Sub/Entry" was set, 0 if it kept its
     * default.
     */
    unsigned int
    line_of(const std::string &entry_path) const;

    /**
     * Give an InputError that names a parameter path its file and line.
     */
    InputError
    locate(const InputError &error) const;

    /** The file read last. */
    const std::string &
    file_name() const;

    /**
     * Name a parameter that has moved: a file that still sets the entry
     * (or opens the subsection) @p old_path gets an error that names
     * @p new_path, instead of "unknown entry".
     */
    void
    add_moved(const std::string &old_path, const std::string &new_path);

  private:
    dealii::ParameterHandler           &prm;
    std::string                         file;
    std::map<std::string, unsigned int> entry_lines;
    std::map<std::string, std::string>  moved;
  };
} // namespace sulcus

#endif
