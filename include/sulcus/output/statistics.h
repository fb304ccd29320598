#ifndef sulcus_output_statistics_h
#define sulcus_output_statistics_h

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace sulcus
{
  /** Values of the statistics columns of one row, by column name. */
  using StatisticsRow = std::map<std::string, double>;

  /**
   * statistics.csv: one row per postprocessed step, the header first. The
   * columns and their order are a contract that scripts rely on
   * (doc/architecture.md); values are written with 12 significant digits
   * so that runs can be compared to 1e-8, and a column that was not
   * computed for a row is left empty.
   */
  class Statistics
  {
  public:
    /** The columns, in their order. */
    static const std::vector<std::string> &
    columns();

    /**
     * Open @p filename and write the header (only where @p active); a
     * resumed run appends to the rows its checkpoint put back.
     */
    void
    open(const std::string &filename, bool active, bool resumed = false);

    /** Append a row; every name in @p row must be one of columns(). */
    void
    add_row(const StatisticsRow &row);

  private:
    std::ofstream out;
    bool          is_active = false;
  };
} // namespace sulcus

#endif
