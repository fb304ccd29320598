#include <sulcus/model/elastic_response.h>
#include <sulcus/model/term.h>
#include <sulcus/physics/growth_law.h>

namespace sulcus
{
  /**
   * The stored energy of the grown body, ∫ det G W(F G⁻¹) dV with the
   * neo-Hookean W of doc/theory.md, its residual ∫ P : ∇δu dV and its
   * consistent tangent ∫ ∇δu : dP/dF : ∇Δu dV. Always on.
   */
  template <int dim>
  class ElasticGrowthTerm : public Term<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &)
    {
    }

    std::string
    name() const override
    {
      return "elastic growth";
    }

    void
    initialize(const ModelAccess<dim> &a) override
    {
      access = &a;
    }

    bool
    is_elastic_energy() const override
    {
      return true;
    }

    void
    set_time(double, double) override
    {
      h = access->growth.current_thickness();
    }

    typename Term<dim>::CellPart
    cell_part() const override
    {
      return Term<dim>::CellPart::point_stress;
    }

    bool
    point_stress(const unsigned int    first,
                 const unsigned int    n,
                 const Tensor<2, dim> *F,
                 const double         *JxW,
                 Tensor<2, dim>       *P,
                 double               &energy) override
    {
      for (unsigned int q = 0; q < n; ++q)
      {
        const unsigned int k = first + q;
        if (!elastic_response(access->points,
                              k,
                              access->points.growth(k),
                              access->profile,
                              h,
                              F[q],
                              false,
                              response))
          return false;
        P[q] += response.P;
        energy += response.energy * JxW[q];
      }
      return true;
    }

    bool
    assemble_cell(const CellState<dim> &state,
                  LocalSystem          &local,
                  double               &energy) override
    {
      const FEValues<dim> &fe_values = *state.fe_values;
      const unsigned int   n         = local.residual.size();
      grad_N.resize(n);
      for (unsigned int q = 0; q < state.F.size(); ++q)
      {
        const unsigned int k = state.first_point + q;
        if (!elastic_response(access->points,
                              k,
                              access->points.growth(k),
                              access->profile,
                              h,
                              state.F[q],
                              local.with_matrix,
                              response))
          return false;
        const double JxW = fe_values.JxW(q);
        energy += response.energy * JxW;
        for (unsigned int i = 0; i < n; ++i)
          grad_N[i] = fe_values.shape_grad_component(i, q, state.component[i]);
        for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int ci = state.component[i];
          local.residual(i) += (response.P[ci] * grad_N[i]) * JxW;
          if (!local.with_matrix)
            continue;
          // C[ci][J][cj][L] gN_i[J]: contract once per i.
          Tensor<2, dim> row;
          for (unsigned int J = 0; J < dim; ++J)
            row += grad_N[i][J] * response.dP_dF[ci][J];
          for (unsigned int j = 0; j < n; ++j)
            local.matrix(i, j) += (row[state.component[j]] * grad_N[j]) * JxW;
        }
      }
      return true;
    }

  private:
    const ModelAccess<dim>     *access = nullptr;
    double                      h      = 1.;
    MaterialResponse<dim>       response;
    std::vector<Tensor<1, dim>> grad_N;
  };
} // namespace sulcus

SULCUS_REGISTER_TERM(sulcus::ElasticGrowthTerm,
                     "elastic growth",
                     "the stored energy of the grown neo-Hookean body.",
                     0)
