#ifndef sulcus_morph_disk_commands_h
#define sulcus_morph_disk_commands_h

#include <string>
#include <vector>

namespace sulcus
{
  /** sulcus-morph diskmap: disk conformal map and its distortion. */
  int
  diskmap_command(const std::vector<std::string> &args);

  /** sulcus-morph similarity: s_p of two surfaces through their disks. */
  int
  similarity_command(const std::vector<std::string> &args);

  /** sulcus-morph perturb: smoothed or noisy copies for robustness tests. */
  /** sulcus-morph convert: a surface and its per-vertex data, reformatted. */
  int
  convert_command(const std::vector<std::string> &args);

  int
  perturb_command(const std::vector<std::string> &args);
} // namespace sulcus

#endif
