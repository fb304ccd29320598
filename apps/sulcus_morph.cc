/**
 * sulcus-morph: curvature, shape index, histograms and gyrification of
 * triangle surfaces (MRI reconstructions and sulcus output).
 *
 *   sulcus-morph SUBCOMMAND ARGS... [--json]
 *
 * Exit codes: 0 done, 2 bad input (one line "sulcus-morph: error: ..."),
 * 3 a disk map that folds triangles over (diskmap, similarity: written,
 * but not a result), 1 internal error.
 */

#include <sulcus/base/input_error.h>
#include <sulcus/morph/morph_commands.h>

#include <malloc.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

int
main(int argc, char **argv)
{
  // The commands build and drop vectors of tens of megabytes on large
  // surfaces (half-edges, neighbourhoods, fields). glibc gives each such
  // block fresh pages by mmap and returns them on free, so every one is
  // paid again in page faults: on a million faces that doubled the
  // topology's time. Keep them in the heap and the heap untrimmed.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h")
  {
    std::cout << sulcus::morph_usage();
    return args.empty() ? 2 : 0;
  }
  try
  {
    return sulcus::run_morph_command(args);
  }
  catch (const sulcus::InputError &e)
  {
    std::cerr << "sulcus-morph: error: " << e.located_message() << std::endl;
    return 2;
  }
  catch (const std::exception &e)
  {
    std::cerr << "sulcus-morph: internal error: " << e.what() << std::endl;
    return 1;
  }
}
