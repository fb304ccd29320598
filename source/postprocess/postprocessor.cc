#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  template <int dim>
  PostprocessAccess<dim>::PostprocessAccess(
    const Discretisation<dim>           &discretisation,
    Model<dim>                          &model,
    const Scene<dim>                    &scene,
    const TrilinosWrappers::MPI::Vector &solution,
    const std::string                   &output_directory,
    const ConditionalOStream            &pcout,
    TimerOutput                         &timer,
    std::function<double()>              wall_time)
      : discretisation(discretisation)
      , model(model)
      , scene(scene)
      , solution(solution)
      , output_directory(output_directory)
      , pcout(pcout)
      , timer(timer)
      , wall_time(std::move(wall_time))
  {
  }



  template <int dim>
  const TrilinosWrappers::MPI::Vector &
  PostprocessAccess<dim>::ghosted_solution()
  {
    if (!ghosted)
    {
      ghosted.emplace();
      discretisation.reinit_ghosted(*ghosted);
      *ghosted = solution;
    }
    return *ghosted;
  }



  template <int dim>
  const DeformedSurface<dim> &
  PostprocessAccess<dim>::surface()
  {
    if (!deformed)
    {
      deformed.emplace();
      deformed->gather(discretisation.dof_handler,
                       ghosted_solution(),
                       scene.outer_surface_ids());
    }
    return *deformed;
  }



  template <int dim>
  void
  PostprocessAccess<dim>::new_step()
  {
    ghosted.reset();
    deformed.reset();
  }



  template <int dim>
  void
  Postprocessor<dim>::parse_parameters(ParameterHandler &)
  {
  }



  template <int dim>
  bool
  Postprocessor<dim>::enabled(PostprocessAccess<dim> &) const
  {
    return true;
  }



  template <int dim>
  void
  StatisticsPostprocessor<dim>::declare_cadence(ParameterHandler  &prm,
                                                const std::string &name,
                                                const std::string &what)
  {
    prm.enter_subsection("Postprocessors");
    prm.enter_subsection(name);
    prm.declare_entry("Every",
                      "1",
                      Patterns::Integer(0),
                      "Compute " + what
                        + " after every this many accepted steps (and for "
                          "the initial state); 0: never. Columns not "
                          "computed at a row of statistics.csv are empty.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  void
  StatisticsPostprocessor<dim>::parse_cadence(ParameterHandler  &prm,
                                              const std::string &name)
  {
    prm.enter_subsection("Postprocessors");
    prm.enter_subsection(name);
    every = prm.get_integer("Every");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  bool
  StatisticsPostprocessor<dim>::due(const StepInfo &info) const
  {
    return !info.final && every > 0 && info.step % every == 0;
  }



  template <int dim>
  void
  Postprocessor<dim>::save_state(CheckpointRecord &, const std::string &) const
  {
  }



  template <int dim>
  void
  Postprocessor<dim>::load_state(const CheckpointRecord &, const std::string &)
  {
  }



  template class PostprocessAccess<2>;
  template class PostprocessAccess<3>;
  template class Postprocessor<2>;
  template class Postprocessor<3>;
  template class StatisticsPostprocessor<2>;
  template class StatisticsPostprocessor<3>;
} // namespace sulcus
