#include <sulcus/base/input_error.h>
#include <sulcus/solver/time_integrator.h>

namespace sulcus
{
  template <int dim>
  void
  TimeIntegrator<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0.),
                      "Grow from t = 0 to this t (schedules are defined on "
                      "[0, 1]).");
    prm.leave_subsection();
    PluginList<TimeIntegrator<2>>::declare_selection(prm,
                                                     "Time integration",
                                                     "Method",
                                                     "quasi-static",
                                                     "How the state moves in "
                                                     "t.");
  }



  template <int dim>
  std::unique_ptr<TimeIntegrator<dim>>
  TimeIntegrator<dim>::create(ParameterHandler &prm)
  {
    return PluginList<TimeIntegrator<dim>>::create_selected(prm,
                                                            "Time integration",
                                                            "Method");
  }



  template <int dim>
  double
  TimeIntegrator<dim>::parse_end_time(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    const double end = prm.get_double("End time");
    prm.leave_subsection();
    if (!(end > 0.))
      throw InputError("Time integration/End time", "the end time must be > 0");
    return end;
  }



  template class TimeIntegrator<2>;
  template class TimeIntegrator<3>;
} // namespace sulcus
