#include <deal.II/base/mpi.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>

#include <algorithm>
#include <cmath>

namespace sulcus
{
  /**
   * The largest nodal reaction |r_i| at the DoFs the scene constrains (the
   * 3-2-1 point supports of a free body, a symmetry plane, a clamped base,
   * the Dirichlet boundary of the box), from the residual assembled
   * without constraints at the current state (column `support_reaction`).
   * A free body under self-equilibrated growth has statically determinate
   * supports: their reactions must vanish to the Newton tolerance, which
   * checks that they do not constrain the deformation.
   */
  template <int dim>
  class SupportReaction : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm, "Support reaction", "the largest support reaction");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Support reaction");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo &,
            StatisticsRow &row) override
    {
      const Discretisation<dim>    &disc = access.discretisation;
      TrilinosWrappers::MPI::Vector residual, raw;
      disc.reinit_owned(residual);
      disc.reinit_owned(raw);
      const Assembly a
        = access.model.assemble(access.solution, residual, nullptr, &raw);
      double largest = 0.;
      if (a.valid)
        for (const auto i : disc.support_dofs)
          largest = std::max(largest, std::abs(raw(i)));
      row["support_reaction"] = Utilities::MPI::max(largest, disc.comm);
    }
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SupportReaction,
                              "support reaction",
                              "the largest reaction at the supports.",
                              50)
