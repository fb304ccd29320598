#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  /**
   * The columns every row has: where the run is (step, stage, t, Δt,
   * mesh size), what the step cost (Newton and linear iterations,
   * cut-backs, wall time) and the state's energies, min det F and the
   * cortical thickness h(t).
   */
  template <int dim>
  class StepStatistics : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm, "Step statistics", "the step, energy and timing columns");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Step statistics");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow          &row) override
    {
      const StepReport *r = info.report;
      row["step"]         = info.step;
      row["stage"]        = info.stage;
      row["t"]            = info.t;
      row["dt"]           = r != nullptr ? r->dt : 0.;
      row["n_active_cells"]
        = access.discretisation.triangulation.n_global_active_cells();
      row["n_dofs"]            = access.discretisation.dof_handler.n_dofs();
      row["newton_iterations"] = r != nullptr ? r->newton_iterations : 0;
      row["linear_iterations"] = r != nullptr ? r->linear_iterations : 0;
      row["cutbacks"]          = r != nullptr ? r->cutbacks : 0;
      row["elastic_energy"]    = info.state.energy;
      row["min_J"]             = info.state.min_J;
      row["wall_time_s"]       = access.wall_time();
      row["thickness"]         = access.model.profile().thickness(info.t);
      row["dissipated_energy"] = access.model.dissipated_energy();
    }
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::StepStatistics,
                              "step statistics",
                              "step, time, mesh, work and energy columns.",
                              0)
