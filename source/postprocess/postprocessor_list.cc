#include <sulcus/postprocess/postprocessor_list.h>

namespace sulcus
{
  template <int dim>
  void
  PostprocessorList<dim>::declare_parameters(ParameterHandler &prm)
  {
    PluginList<Postprocessor<2>>::declare_parameters(prm);
  }



  template <int dim>
  PostprocessorList<dim>::PostprocessorList(ParameterHandler &prm)
  {
    for (const auto &entry : PluginList<Postprocessor<dim>>::entries())
    {
      list.push_back(entry.create());
      list.back()->parse_parameters(prm);
    }
  }



  template <int dim>
  void
  PostprocessorList<dim>::initialize(PostprocessAccess<dim> &access)
  {
    std::vector<std::unique_ptr<Postprocessor<dim>>> enabled;
    for (auto &p : list)
      if (p->enabled(access))
        enabled.push_back(std::move(p));
    list = std::move(enabled);
  }



  template <int dim>
  StatisticsRow
  PostprocessorList<dim>::execute(PostprocessAccess<dim> &access,
                                  const StepInfo         &info,
                                  Statistics             &statistics)
  {
    access.new_step();
    StatisticsRow row;
    for (auto &p : list)
      if (p->due(info))
        p->execute(access, info, row);
    if (!row.empty())
      statistics.add_row(row);
    return row;
  }



  template class PostprocessorList<2>;
  template class PostprocessorList<3>;
} // namespace sulcus
