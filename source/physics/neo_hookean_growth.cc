#include <sulcus/physics/neo_hookean_growth.h>

#include <cmath>

namespace sulcus
{
  namespace
  {
    /** Embed a dim×dim tensor into 3×3 with @p fill on the extra diagonal. */
    template <int dim>
    Tensor<2, 3>
    embed(const Tensor<2, dim> &T, const double fill)
    {
      Tensor<2, 3> E;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          E[i][j] = (i < dim && j < dim) ? T[i][j] : (i == j ? fill : 0.);
      return E;
    }
  } // namespace



  template <int dim>
  bool
  NeoHookeanGrowth<dim>::evaluate(const Tensor<2, dim>    &F,
                                  const GrowthTensor<dim> &G,
                                  const double             mu,
                                  const double             kappa,
                                  const bool               need_tangent,
                                  MaterialResponse<dim>   &out)
  {
    return evaluate(
      F, G.inverse(), G.determinant(), mu, kappa, need_tangent, out);
  }



  template <int dim>
  bool
  NeoHookeanGrowth<dim>::evaluate(const Tensor<2, dim>  &F_in,
                                  const Tensor<2, dim>  &G_inverse,
                                  const double           detG,
                                  const double           mu,
                                  const double           kappa,
                                  const bool             need_tangent,
                                  MaterialResponse<dim> &out)
  {
    const Tensor<2, 3> Gi = embed<dim>(G_inverse, 1.);
    const Tensor<2, 3> A  = embed<dim>(F_in, 1.) * Gi;
    const double       J  = determinant(A);
    if (!(J > 0.) || !std::isfinite(J))
      return false;
    const Tensor<2, 3> Ai   = invert(A); // A⁻¹, so A⁻ᵀ_ij = Ai[j][i]
    const double       I1   = scalar_product(A, A);
    const double       Jm23 = std::pow(J, -2. / 3.);
    const double       a    = mu * Jm23;
    const double       b    = kappa * J * (J - 1.);

    out.J_A = J;
    out.energy
      = detG
        * (0.5 * mu * (Jm23 * I1 - 3.) + 0.5 * kappa * (J - 1.) * (J - 1.));

    // ∂W/∂A = μ J^(-2/3) (A - I1/3 A⁻ᵀ) + K J (J - 1) A⁻ᵀ
    Tensor<2, 3> dW;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        dW[i][j] = a * (A[i][j] - I1 / 3. * Ai[j][i]) + b * Ai[j][i];

    const Tensor<2, 3> P3 = detG * dW * transpose(Gi);
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        out.P[i][j] = P3[i][j];

    if (!need_tangent)
      return true;

    // ∂²W/∂A_ij∂A_kl, derived from the expression of ∂W/∂A above.
    const double c2 = kappa * (2. * J * J - J);
    Tensor<4, 3> DD;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
      {
        const double Ti = A[i][j] - I1 / 3. * Ai[j][i];
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = 0; l < 3; ++l)
            DD[i][j][k][l] = -2. / 3. * a * Ai[l][k] * Ti
                             + a
                                 * ((i == k && j == l ? 1. : 0.)
                                    - 2. / 3. * A[k][l] * Ai[j][i]
                                    + I1 / 3. * Ai[j][k] * Ai[l][i])
                             + c2 * Ai[l][k] * Ai[j][i]
                             - b * Ai[j][k] * Ai[l][i];
      }

    // Pull back with G⁻¹ on the second and fourth index. G⁻¹ is block
    // diagonal (in-plane / out-of-plane), so the in-plane block only needs
    // the in-plane indices M, N.
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int J_ = 0; J_ < dim; ++J_)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int L = 0; L < dim; ++L)
          {
            double sum = 0.;
            for (unsigned int M = 0; M < dim; ++M)
              for (unsigned int N = 0; N < dim; ++N)
                sum += DD[i][M][k][N] * Gi[J_][M] * Gi[L][N];
            out.dP_dF[i][J_][k][L] = detG * sum;
          }
    return true;
  }



  template class NeoHookeanGrowth<2>;
  template class NeoHookeanGrowth<3>;
} // namespace sulcus
