#include <deal.II/fe/fe_values.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/manufactured_solution.h>
#include <sulcus/model/material_points.h>
#include <sulcus/model/term.h>
#include <sulcus/physics/cortical_profile.h>

namespace sulcus
{
  /**
   * The body force b = -Div P(I + ∇u*) of a manufactured solution u*, as
   * the potential -∫ b·u dV: it makes u* the exact solution, so that the
   * discretisation error can be measured (doc/verification.md). On when
   * the manufactured solution is.
   */
  template <int dim>
  class BodyForceTerm : public Term<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &)
    {
    }

    std::string
    name() const override
    {
      return "manufactured body force";
    }

    void
    initialize(const ModelAccess<dim> &a) override
    {
      access = &a;
    }

    bool
    enabled() const override
    {
      return access->manufactured.enabled;
    }

    TermNeeds
    needs() const override
    {
      TermNeeds n;
      n.values = true;
      return n;
    }

    void
    set_time(double, double) override
    {
      const Discretisation<dim> &disc   = access->discretisation;
      const MaterialPoints<dim> &points = access->points;
      const CorticalProfile     &prof   = access->profile;
      // The Model has moved the manufactured solution to t already.
      const ManufacturedSolution<dim> &u_star = access->manufactured;
      const unsigned int               nq     = disc.quadrature.size();
      const double                     h = access->growth.current_thickness();
      forces.assign(points.n_points(), Tensor<1, dim>());
      FEValues<dim> fe_values(disc.mapping,
                              disc.fe,
                              disc.quadrature,
                              update_quadrature_points);
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < nq; ++q)
          {
            const unsigned int k = points.index(cell->active_cell_index(), q);
            const double       mu
              = prof.shear_modulus(points.geometry(k).distance, h);
            forces[k] = u_star.body_force(fe_values.quadrature_point(q),
                                          points.growth(k),
                                          mu,
                                          prof.bulk_ratio * mu);
          }
        }
    }

    bool
    assemble_cell(const CellState<dim> &state,
                  LocalSystem          &local,
                  double               &energy) override
    {
      const FEValues<dim> &fe_values = *state.fe_values;
      const unsigned int   n         = local.residual.size();
      for (unsigned int q = 0; q < state.u.size(); ++q)
      {
        const Tensor<1, dim> &b   = forces[state.first_point + q];
        const double          JxW = fe_values.JxW(q);
        energy -= b * state.u[q] * JxW;
        for (unsigned int i = 0; i < n; ++i)
          local.residual(i)
            -= b[state.component[i]]
               * fe_values.shape_value_component(i, q, state.component[i])
               * JxW;
      }
      return true;
    }

  private:
    const ModelAccess<dim>     *access = nullptr;
    std::vector<Tensor<1, dim>> forces;
  };
} // namespace sulcus

SULCUS_REGISTER_TERM(sulcus::BodyForceTerm,
                     "manufactured body force",
                     "the body force that makes a manufactured displacement "
                     "the exact solution.",
                     2)
