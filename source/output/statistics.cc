#include <sulcus/base/record_file.h>
#include <sulcus/output/statistics.h>

#include <algorithm>
#include <stdexcept>

namespace sulcus
{
  const std::vector<std::string> &
  Statistics::columns()
  {
    static const std::vector<std::string> names = {"step",
                                                   "stage",
                                                   "t",
                                                   "dt",
                                                   "n_active_cells",
                                                   "n_dofs",
                                                   "newton_iterations",
                                                   "linear_iterations",
                                                   "cutbacks",
                                                   "elastic_energy",
                                                   "surface_measure",
                                                   "volume",
                                                   "gyrification_index",
                                                   "min_J",
                                                   "wall_time_s",
                                                   "thickness",
                                                   "dissipated_energy",
                                                   "self_intersections",
                                                   "displacement_l2_error",
                                                   "displacement_h1_error",
                                                   "support_reaction",
                                                   "contact_pairs",
                                                   "contact_edge_pairs",
                                                   "contact_energy",
                                                   "max_penetration",
                                                   "max_relative_penetration"};
    return names;
  }



  void
  Statistics::open(const std::string &filename,
                   const bool         active,
                   const bool         resumed)
  {
    is_active = active;
    if (!is_active)
      return;
    std::string header;
    for (const auto &name : columns())
      header += (header.empty() ? "" : ",") + name;
    open_record_file(out, filename, header, resumed);
  }



  void
  Statistics::add_row(const StatisticsRow &row)
  {
    const auto &names = columns();
    for (const auto &entry : row)
      if (std::find(names.begin(), names.end(), entry.first) == names.end())
        throw std::logic_error("statistics column '" + entry.first
                               + "' is not one of Statistics::columns()");
    if (!is_active)
      return;
    out.precision(12);
    for (unsigned int i = 0; i < names.size(); ++i)
    {
      if (i > 0)
        out << ',';
      const auto value = row.find(names[i]);
      if (value != row.end())
        out << value->second;
    }
    out << std::endl;
  }
} // namespace sulcus
