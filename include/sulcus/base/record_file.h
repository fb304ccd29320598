#ifndef sulcus_base_record_file_h
#define sulcus_base_record_file_h

#include <fstream>
#include <string>

namespace sulcus
{
  /**
   * Open the CSV record @p filename (statistics.csv, explicit.csv,
   * adaptation.csv) for the rows of a run: a new run starts it with
   * @p header; a run resumed from a checkpoint appends to it, since the
   * checkpoint put back the rows written up to it (and none after it).
   * Throws if the file cannot be written.
   */
  void
  open_record_file(std::ofstream     &out,
                   const std::string &filename,
                   const std::string &header,
                   bool               resumed);
} // namespace sulcus

#endif
