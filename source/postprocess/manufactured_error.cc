#include <deal.II/base/quadrature_lib.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  /**
   * The L2 and H1-seminorm errors of the displacement against a
   * manufactured solution (columns `displacement_l2_error`,
   * `displacement_h1_error`), with a Gauss rule of p + 2 points. Only when
   * the manufactured solution is on.
   */
  template <int dim>
  class ManufacturedError : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm,
        "Manufactured solution error",
        "the errors against the manufactured solution");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Manufactured solution error");
    }

    bool
    enabled(PostprocessAccess<dim> &access) const override
    {
      return access.model.manufactured().enabled;
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow          &row) override
    {
      TimerOutput::Scope         scope(access.timer, "statistics");
      const Discretisation<dim> &disc  = access.discretisation;
      ManufacturedSolution<dim> &exact = access.model.manufactured();
      exact.set_time(info.t);
      const QGauss<dim>           quadrature(disc.degree + 2);
      Vector<float>               cellwise(disc.triangulation.n_active_cells());
      const VectorTools::NormType norms[2]
        = {VectorTools::L2_norm, VectorTools::H1_seminorm};
      const char *const names[2]
        = {"displacement_l2_error", "displacement_h1_error"};
      for (unsigned int k = 0; k < 2; ++k)
      {
        VectorTools::integrate_difference(disc.mapping,
                                          disc.dof_handler,
                                          access.ghosted_solution(),
                                          exact,
                                          cellwise,
                                          quadrature,
                                          norms[k]);
        row[names[k]] = VectorTools::compute_global_error(disc.triangulation,
                                                          cellwise,
                                                          norms[k]);
      }
    }
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::ManufacturedError,
                              "manufactured solution error",
                              "errors against the manufactured solution.",
                              40)
