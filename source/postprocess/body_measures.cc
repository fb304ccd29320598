#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  /** The deformed volume ∫ det F dV (area in 2D): column `volume`. */
  template <int dim>
  class BodyMeasures : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(prm,
                                                    "Volume",
                                                    "the deformed volume");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Volume");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo &,
            StatisticsRow &row) override
    {
      TimerOutput::Scope               scope(access.timer, "statistics");
      const Discretisation<dim>       &disc = access.discretisation;
      FEValues<dim>                    fe_values(disc.mapping,
                              disc.fe,
                              disc.quadrature,
                              update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(disc.quadrature.size());
      double                           volume = 0.;
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[disp].get_function_gradients(access.ghosted_solution(),
                                                 grads);
          for (unsigned int q = 0; q < grads.size(); ++q)
            volume
              += determinant(deformation_gradient(grads[q])) * fe_values.JxW(q);
        }
      row["volume"] = Utilities::MPI::sum(volume, disc.comm);
    }
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::BodyMeasures,
                              "volume",
                              "the deformed volume.",
                              10)
