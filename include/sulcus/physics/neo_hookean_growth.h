#ifndef sulcus_physics_neo_hookean_growth_h
#define sulcus_physics_neo_hookean_growth_h

#include <deal.II/base/tensor.h>

#include <sulcus/physics/growth_tensor.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * What the material law returns at one point: the energy per reference
   * volume det G · W(A), the first Piola–Kirchhoff stress P and, if asked
   * for, the consistent tangent dP/dF.
   */
  /** F = I + ∇u from the displacement gradient. */
  template <int dim>
  inline Tensor<2, dim>
  deformation_gradient(const Tensor<2, dim> &displacement_gradient)
  {
    Tensor<2, dim> F = displacement_gradient;
    for (unsigned int d = 0; d < dim; ++d)
      F[d][d] += 1.;
    return F;
  }

  template <int dim>
  struct MaterialResponse
  {
    double         energy = 0.;
    double         J_A    = 1.;
    Tensor<2, dim> P;
    Tensor<4, dim> dP_dF;
  };

  /**
   * The compressible neo-Hookean law of the paper applied to the elastic
   * part A = F G⁻¹ of the multiplicative split F = A G (doc/theory.md):
   *
   *   W(A) = μ/2 (J_A^(-2/3) tr(AᵀA) - 3) + K/2 (J_A - 1)²,
   *   P    = det G · ∂W/∂A · G⁻ᵀ,
   *   dP/dF_iJkL = det G · ∂²W/∂A_iM∂A_kN · G⁻¹_JM · G⁻¹_LN.
   *
   * The energy is evaluated in three dimensions in both cases: in 2D (plane
   * strain) F and G⁻¹ are embedded with a 1 in the out-of-plane diagonal,
   * so tr(AᵀA) contains that 1 and the exponent stays -2/3. The 2D stress
   * and tangent are the in-plane blocks of the 3D ones; one code path
   * serves both dimensions.
   */
  template <int dim>
  class NeoHookeanGrowth
  {
  public:
    /**
     * Evaluate at deformation gradient @p F with growth @p G, shear modulus
     * @p mu and bulk modulus @p kappa. Returns false (and leaves @p out
     * unspecified) if det A <= 0, where the energy is not defined.
     */
    static bool
    evaluate(const Tensor<2, dim>    &F,
             const GrowthTensor<dim> &G,
             double                   mu,
             double                   kappa,
             bool                     need_tangent,
             MaterialResponse<dim>   &out);

    /**
     * The same for a general inelastic part given by its inverse
     * @p G_inverse and determinant @p det_G, A = F @p G_inverse: the
     * growth of a stage that starts from a pre-strained state
     * (MaterialPoints). @p G_inverse must not couple the plane of a 2D
     * body with its normal, which holds for every dim×dim tensor.
     */
    static bool
    evaluate(const Tensor<2, dim>  &F,
             const Tensor<2, dim>  &G_inverse,
             double                 det_G,
             double                 mu,
             double                 kappa,
             bool                   need_tangent,
             MaterialResponse<dim> &out);
  };
} // namespace sulcus

#endif
