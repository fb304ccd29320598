#ifndef sulcus_base_checkpoint_record_h
#define sulcus_base_checkpoint_record_h

#include <map>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * The scalar state of a run's objects in a checkpoint: named numbers,
   * lists of numbers and texts. Each object writes its own entries under
   * its own prefix ("integrator.dt", "postprocessor.solution output.next")
   * and reads them back on resume. The file is plain text, one
   * "key = value" line per entry, so that a user can see what a checkpoint
   * holds; numbers are written with 17 significant digits, which reads
   * back every double exactly, so that a resumed run continues bit for bit.
   * A missing key or a malformed line is an InputError naming the file and
   * the line.
   */
  class CheckpointRecord
  {
  public:
    void
    set(const std::string &key, double value);

    void
    set(const std::string &key, const std::vector<double> &values);

    void
    set_text(const std::string &key, const std::string &value);

    bool
    has(const std::string &key) const;

    double
    number(const std::string &key) const;

    /** A number that must be a whole number in [0, 2^32). */
    unsigned int
    count(const std::string &key) const;

    std::vector<double>
    numbers(const std::string &key) const;

    std::string
    text(const std::string &key) const;

    /** Write every entry to @p filename (throws if it cannot). */
    void
    write(const std::string &filename) const;

    /** The entries of @p filename, as write() made them. */
    static CheckpointRecord
    read(const std::string &filename);

  private:
    /** The entry of @p key, or an InputError that names it. */
    const std::string &
    entry(const std::string &key) const;

    /** Values as written; where each came from (for errors). */
    std::map<std::string, std::string> values;
    std::string                        source = "<checkpoint>";
  };
} // namespace sulcus

#endif
