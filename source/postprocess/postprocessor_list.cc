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
      names.push_back(entry.name);
      list.back()->parse_parameters(prm);
    }
  }



  template <int dim>
  void
  PostprocessorList<dim>::initialize(PostprocessAccess<dim> &access)
  {
    std::vector<std::unique_ptr<Postprocessor<dim>>> enabled;
    std::vector<std::string>                         enabled_names;
    for (unsigned int i = 0; i < list.size(); ++i)
      if (list[i]->enabled(access))
      {
        enabled.push_back(std::move(list[i]));
        enabled_names.push_back(names[i]);
      }
    list  = std::move(enabled);
    names = std::move(enabled_names);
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



  template <int dim>
  void
  PostprocessorList<dim>::save_state(CheckpointRecord &record) const
  {
    for (unsigned int i = 0; i < list.size(); ++i)
      list[i]->save_state(record, "postprocessor." + names[i] + ".");
  }



  template <int dim>
  void
  PostprocessorList<dim>::load_state(const CheckpointRecord &record)
  {
    for (unsigned int i = 0; i < list.size(); ++i)
      list[i]->load_state(record, "postprocessor." + names[i] + ".");
  }



  template class PostprocessorList<2>;
  template class PostprocessorList<3>;
} // namespace sulcus
