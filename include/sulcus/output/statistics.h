#ifndef sulcus_output_statistics_h
#define sulcus_output_statistics_h

#include <fstream>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * statistics.csv (DESIGN.md §2): one row per accepted growth step, the
   * header first. Columns are fixed at construction; values are written
   * with 12 significant digits so that runs can be compared to 1e-8.
   */
  class Statistics
  {
  public:
    /** The contract columns followed by sulcus' own. */
    static const std::vector<std::string> &
    columns();

    /** Open @p filename and write the header (only where @p active). */
    void
    open(const std::string &filename, bool active);

    /** Append a row; @p values in the order of columns(). */
    void
    add_row(const std::vector<double> &values);

  private:
    std::ofstream out;
    bool          is_active = false;
  };
} // namespace sulcus

#endif
