#ifndef sulcus_physics_growth_law_h
#define sulcus_physics_growth_law_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <sulcus/base/expression.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/growth_tensor.h>

#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * What the growth law needs to know of a material point; all of it is
   * fixed in the reference configuration of a stage, so it is computed once
   * per mesh and never transported in time.
   */
  template <int dim>
  struct GrowthPoint
  {
    /** Distance d to the outer surface. */
    double distance = 0.;
    /** Unit vector N towards the closest point of the outer surface. */
    Tensor<1, dim> normal;
    /** Growth mask m(X) in [0, 1] (1 = grows). */
    double mask = 1.;
    /** Symmetry-breaking perturbation ξ(X), of unit RMS. */
    double noise = 0.;
  };

  /**
   * The tangential growth stretch s(X, t) of G = s I + (1 - s) N⊗N in the
   * two schedules of doc/theory.md:
   *
   * - "ratio" (the paper's Eq. 7 read literally): g = g_w(t) + m σ(d, t)
   *   (g_g(t) - g_w(t)), s = √g;
   * - "rate" (the Tallinen-family codes): s = exp(∫₀ᵗ [α_w + m (α_g - α_w)
   *   σ(d, h(τ))] dτ), the time integral by Gauss quadrature in τ, so that
   *   no history is stored.
   *
   * In both, the seeded perturbation scales the growth part:
   * s ← 1 + (s - 1)(1 + ε ξ(X)), which leaves non-growing material exactly
   * unstrained.
   */
  template <int dim>
  class GrowthLaw
  {
  public:
    enum class Schedule
    {
      ratio,
      rate
    };

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    /**
     * Evaluate the time-dependent parts at @p t: h(t), g_g(t), g_w(t) and
     * the thickness at the τ quadrature nodes. Call before stretch().
     */
    void
    set_time(double t, const CorticalProfile &profile);

    /** Growth stretch s at a point, for the time given to set_time(). */
    double
    stretch(const GrowthPoint<dim> &p) const;

    /** Growth tensor at a point, for the time given to set_time(). */
    GrowthTensor<dim>
    growth_tensor(const GrowthPoint<dim> &p) const;

    /** Whether G = s I (Direction = isotropic) rather than tangential. */
    bool
    is_isotropic() const;

    /** The mask m(X), clipped to [0, 1]. */
    double
    mask(const Point<dim> &X) const;

    /** The perturbation ξ(X): a seeded sum of plane waves, unit RMS. */
    double
    noise(const Point<dim> &X) const;

    /**
     * The file of per-vertex mask values (Growth mask data; empty if none)
     * and its field (empty: its only one); VertexMask reads them.
     */
    const std::string &
    mask_data_file() const
    {
      return mask_data;
    }
    const std::string &
    mask_data_field() const
    {
      return mask_field;
    }

    /** h at the time given to set_time(). */
    double
    current_thickness() const;

    Schedule schedule = Schedule::rate;

    /** G = s I instead of tangential growth (verification only). */
    bool isotropic = false;

  private:
    const CorticalProfile *profile = nullptr;

    Expression<1>   gray_ratio;
    Expression<1>   white_ratio;
    double          alpha_gray  = 1.9;
    double          alpha_white = 0.;
    Expression<dim> mask_function;
    bool            mask_is_one = true;
    std::string     mask_data;
    std::string     mask_field;
    unsigned int    tau_intervals = 20;

    double                      amplitude = 0.;
    std::vector<Tensor<1, dim>> wave_vectors;
    std::vector<double>         phases;

    double              t_now           = 0.;
    double              h_now           = 1.;
    double              gray_ratio_now  = 1.;
    double              white_ratio_now = 1.;
    std::vector<double> tau_weights;
    std::vector<double> tau_thickness;
  };
} // namespace sulcus

#endif
