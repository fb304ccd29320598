#ifndef sulcus_physics_cortical_profile_h
#define sulcus_physics_cortical_profile_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/expression.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * The two-layer structure of the brain (paper Eqs. 6-7): the cortex (gray
   * matter) is the layer of thickness h(t) under the outer surface, the core
   * is white matter. Every material property blends the two values with the
   * sigmoid
   *
   *   σ(d, t) = 1 / (1 + exp(β (d/h(t) - 1))),   β = 10 in the paper,
   *
   * of the distance d to the outer surface; σ ≈ 1 in the cortex, ≈ 0 deep
   * inside. This class holds that sigmoid and the moduli
   * μ(d) = μ_w + (μ_g - μ_w) σ and K = (K/μ) μ.
   */
  class CorticalProfile
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    /** Cortical thickness h(t) > 0. */
    double
    thickness(double t) const;

    /**
     * σ in [0, 1] at distance @p d for the thickness @p h = h(t). The
     * thickness is passed in rather than t so that callers evaluate the
     * expression h(t) once per time, not once per quadrature point.
     */
    double
    cortex_weight(double d, double h) const;

    /** Shear modulus μ(d) for thickness @p h. */
    double
    shear_modulus(double d, double h) const;

    /** Bulk modulus K = (K/μ) μ(d) for thickness @p h. */
    double
    bulk_modulus(double d, double h) const;

    double mu_gray    = 1.;
    double mu_white   = 1.;
    double bulk_ratio = 5.;
    double sharpness  = 10.;

  private:
    Expression<1> h;
  };
} // namespace sulcus

#endif
