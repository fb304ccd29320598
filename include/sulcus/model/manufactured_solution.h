#ifndef sulcus_model_manufactured_solution_h
#define sulcus_model_manufactured_solution_h

#include <deal.II/base/function.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <sulcus/physics/growth_tensor.h>

#include <memory>
#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * The method of manufactured solutions for the finite-strain operator: a
   * displacement u*(X, t) given as expressions is made the exact solution
   * by the body force b = -Div P(I + ∇u*) and by taking u* as Dirichlet
   * data on the whole boundary. The derivatives are taken numerically with
   * fourth-order central differences (step δ = 1e-3 for ∇u*, nested for
   * Div P), whose error, O(δ⁴) ≈ 1e-12, is far below the discretisation
   * errors measured with it. The body force assumes the growth tensor is
   * the same at neighbouring points (uniform growth), which is what the
   * verification cases use.
   */
  template <int dim>
  class ManufacturedSolution : public Function<dim>
  {
  public:
    ManufacturedSolution();

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    bool enabled = false;

    double
    value(const Point<dim> &p, unsigned int component) const override;

    Tensor<1, dim>
    gradient(const Point<dim> &p, unsigned int component) const override;

    /** ∇u* at @p p (rows: components). */
    Tensor<2, dim>
    displacement_gradient(const Point<dim> &p) const;

    /** b = -Div P at @p p for the material and growth given. */
    Tensor<1, dim>
    body_force(const Point<dim>        &p,
               const GrowthTensor<dim> &G,
               double                   mu,
               double                   kappa) const;

    /** Also passes the time to the expressions. */
    void
    set_time(double t) override;

  private:
    std::shared_ptr<FunctionParser<dim>> u;
  };
} // namespace sulcus

#endif
