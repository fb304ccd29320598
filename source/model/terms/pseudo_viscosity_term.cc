#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/term.h>

namespace sulcus
{
  /**
   * The pseudo-viscous regularisation of the quasi-static steps,
   * η/(2Δt) |u - u_n|²_M in the incremental potential (force
   * (η/Δt) M (u - u_n)): it carries the state through the snap of the
   * folding instability along a path of nearby states, and dissipates
   * (η/Δt) |u - u_n|²_M per accepted step, which the statistics report
   * beside the elastic energy (doc/theory.md). On when Viscosity > 0.
   */
  template <int dim>
  class PseudoViscosityTerm : public Term<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Time integration");
      prm.declare_entry("Viscosity",
                        "0",
                        Patterns::Double(0.),
                        "η of the pseudo-viscous regularisation (η/Δt) "
                        "M (u - u_n) of the quasi-static steps, in units of "
                        "μ t / L²; the dissipated energy is reported in "
                        "statistics.csv.");
      prm.leave_subsection();
    }

    std::string
    name() const override
    {
      return "pseudo-viscosity";
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Time integration");
      viscosity = prm.get_double("Viscosity");
      prm.leave_subsection();
    }

    void
    initialize(const ModelAccess<dim> &a) override
    {
      access = &a;
    }

    bool
    enabled() const override
    {
      return viscosity > 0.;
    }

    TermNeeds
    needs() const override
    {
      TermNeeds n;
      n.values     = eta > 0.;
      n.old_values = eta > 0.;
      return n;
    }

    void
    set_time(double, const double dt) override
    {
      eta = dt > 0. ? viscosity / dt : 0.;
    }

    typename Term<dim>::CellPart
    cell_part() const override
    {
      // No step length (the explicit dynamics): nothing to add.
      return eta > 0. ? Term<dim>::CellPart::cells : Term<dim>::CellPart::none;
    }

    bool
    assemble_cell(const CellState<dim> &state,
                  LocalSystem          &local,
                  double               &energy) override
    {
      if (eta == 0.)
        return true;
      const FEValues<dim> &fe_values = *state.fe_values;
      const unsigned int   n         = local.residual.size();
      N.resize(n);
      for (unsigned int q = 0; q < state.u.size(); ++q)
      {
        const double         JxW = fe_values.JxW(q);
        const Tensor<1, dim> du  = state.u[q] - state.u_old[q];
        energy += 0.5 * eta * du.norm_square() * JxW;
        for (unsigned int i = 0; i < n; ++i)
          N[i] = fe_values.shape_value_component(i, q, state.component[i]);
        for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int ci = state.component[i];
          local.residual(i) += eta * du[ci] * N[i] * JxW;
          if (local.with_matrix)
            for (unsigned int j = 0; j < n; ++j)
              if (state.component[j] == ci)
                local.matrix(i, j) += eta * N[i] * N[j] * JxW;
        }
      }
      return true;
    }

    void
    step_accepted(const TrilinosWrappers::MPI::Vector &u,
                  const TrilinosWrappers::MPI::Vector &u_old,
                  const double                         dt) override
    {
      const Discretisation<dim>       &disc = access->discretisation;
      FEValues<dim>                    fe_values(disc.mapping,
                              disc.fe,
                              disc.quadrature,
                              update_values | update_JxW_values);
      const FEValuesExtractors::Vector disp(0);
      const unsigned int               nq = disc.quadrature.size();
      std::vector<Tensor<1, dim>>      values(nq), old_values(nq);
      double                           sum = 0.;
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[disp].get_function_values(u, values);
          fe_values[disp].get_function_values(u_old, old_values);
          for (unsigned int q = 0; q < nq; ++q)
            sum += (values[q] - old_values[q]).norm_square() * fe_values.JxW(q);
        }
      dissipated += viscosity / dt * Utilities::MPI::sum(sum, disc.comm);
    }

    double
    dissipated_energy() const override
    {
      return dissipated;
    }

    void
    save_state(CheckpointRecord  &record,
               const std::string &prefix) const override
    {
      record.set(prefix + "dissipated", dissipated);
    }

    void
    load_state(const CheckpointRecord &record,
               const std::string      &prefix) override
    {
      dissipated = record.number(prefix + "dissipated");
    }

  private:
    const ModelAccess<dim> *access     = nullptr;
    double                  viscosity  = 0.;
    double                  eta        = 0.;
    double                  dissipated = 0.;
    std::vector<double>     N;
  };
} // namespace sulcus

SULCUS_REGISTER_TERM(sulcus::PseudoViscosityTerm,
                     "pseudo-viscosity",
                     "the viscous regularisation (η/Δt) M (u - u_n) of the "
                     "quasi-static steps.",
                     1)
