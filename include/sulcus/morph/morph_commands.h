#ifndef sulcus_morph_morph_commands_h
#define sulcus_morph_morph_commands_h

#include <string>
#include <vector>

namespace sulcus
{
  /**
   * Runs one sulcus-morph subcommand (curvature, histogram, stats,
   * accuracy, sample) with its arguments (the subcommand first), writing
   * the summary to standard output (one JSON object with --json) and
   * warnings about repaired input to standard error. Bad input is thrown
   * as InputError; the executable turns that into one error line and exit
   * code 2. The contract is in doc/morphometry.md and doc/disk_maps.md.
   */
  int
  run_morph_command(const std::vector<std::string> &args);

  /** The usage text printed by --help. */
  std::string
  morph_usage();
} // namespace sulcus

#endif
