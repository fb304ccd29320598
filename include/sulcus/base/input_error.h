#ifndef sulcus_base_input_error_h
#define sulcus_base_input_error_h

#include <stdexcept>
#include <string>

namespace sulcus
{
  /**
   * An error in what the user gave us: a parameter file, a parameter value
   * or a mesh. It names the place (a parameter path such as
   * "Scene/Radius", later resolved to FILE:LINE by the ParameterReader, or
   * a file and line directly) and says what is wrong. The executables turn
   * it into one line `sulcus: error: ...` and exit code 2.
   */
  class InputError : public std::runtime_error
  {
  public:
    /**
     * An error about the parameter @p entry_path ("Section/Entry"). The
     * line number is filled in by whoever knows the file.
     */
    InputError(const std::string &entry_path, const std::string &message);

    /**
     * An error at a known place of a file (line 0 if the file as a whole is
     * wrong).
     */
    InputError(const std::string &file,
               unsigned int       line,
               const std::string &message);

    /** The parameter path, empty if the error is located by file/line. */
    const std::string &
    entry_path() const;

    /** The file, empty if not yet known. */
    const std::string &
    file() const;

    /** The line in file(), 0 if not known. */
    unsigned int
    line() const;

    /** What is wrong, without the location. */
    const std::string &
    message() const;

    /** The one-line form "FILE:LINE: message". */
    std::string
    located_message() const;

  private:
    std::string  path;
    std::string  file_name;
    unsigned int line_number;
    std::string  text;
  };

  /**
   * A numerical failure that step control could not recover from (det F <=
   * 0 or Newton divergence at the smallest allowed step). The executable
   * writes what was computed and exits with code 3.
   */
  class NumericalFailure : public std::runtime_error
  {
  public:
    explicit NumericalFailure(const std::string &message);
  };


  /**
   * @p text with $NAME and ${NAME} replaced by the environment's values
   * (file entries such as ${SULCUS_DATA_DIR}/...); an unset variable or
   * an unclosed brace is an InputError naming @p entry.
   */
  std::string
  expand_variables(const std::string &text, const std::string &entry);
} // namespace sulcus

#endif
