#ifndef sulcus_base_parameter_reader_h
#define sulcus_base_parameter_reader_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/input_error.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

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
   * A parameter file may describe more than one stage of a run
   * (doc/architecture.md, "Stages"): the blocks `subsection Stage 2` ...
   * `end`, `subsection Stage 3` ..., at the top level of the file, are not
   * read into the handler but kept (stage_blocks()); apply_stage_block()
   * reads one on top of the file, as the changes a later stage makes.
   *
   * We do not use ParameterHandler::parse_input() because its exceptions
   * carry the line only inside a multi-line message; reading the file
   * ourselves and calling ParameterHandler::set() gives the same result with
   * messages we control.
   */
  class ParameterReader
  {
  public:
    /** A line of a parameter file without its comment, and its number. */
    struct Line
    {
      unsigned int number;
      std::string  text;
    };

    /** The block `subsection Stage N` ... `end` of a later stage. */
    struct StageBlock
    {
      /** N, the stage's number (the file's top level is stage 1). */
      unsigned int number = 0;
      /** The line of `subsection Stage N`. */
      unsigned int line = 0;
      /** The line of its `end`. */
      unsigned int end_line = 0;
      /** The lines inside the block. */
      std::vector<Line> lines;
    };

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

    /** The stage blocks of the file read, in order (numbers 2, 3, ...). */
    const std::vector<StageBlock> &
    stage_blocks() const;

    /**
     * Read the stage block @p block on top of what was read: its entries
     * replace those of the file (or of an earlier block), an entry set
     * directly in the block is one of subsection `Stage`, its
     * subsections are those of the file's top level. Returns the paths
     * and lines of the entries it set.
     */
    std::vector<std::pair<std::string, unsigned int>>
    apply_stage_block(const StageBlock &block);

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
    /**
     * Read @p lines, which end at line @p last_line, into the handler. In
     * a stage block (@p block), an entry of the top level goes to
     * subsection `Stage` and entries may replace earlier ones; elsewhere
     * the stage blocks of the top level are collected instead of read.
     */
    std::vector<std::pair<std::string, unsigned int>>
    apply(const std::vector<Line> &lines, unsigned int last_line, bool block);

    dealii::ParameterHandler           &prm;
    std::vector<StageBlock>             blocks;
    std::string                         file;
    std::map<std::string, unsigned int> entry_lines;
    std::map<std::string, std::string>  moved;
  };
} // namespace sulcus

#endif
