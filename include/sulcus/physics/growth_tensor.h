#ifndef sulcus_physics_growth_tensor_h
#define sulcus_physics_growth_tensor_h

#include <deal.II/base/tensor.h>

#include <cmath>

namespace sulcus
{
  using namespace dealii;

  /**
   * The growth tensor of doc/theory.md, G = s I + (1 - s) N⊗N: a tangential
   * stretch s (s = √g in the paper's "ratio" form) and none along the unit
   * normal N to the outer surface. In 2D it acts in the plane; the
   * out-of-plane direction of the plane-strain body does not grow.
   * Its inverse has the same form with 1/s, and det G = s^(dim-1).
   * With @p isotropic set, G = s I instead (det G = s^dim): the case of
   * free homogeneous growth, which must leave the body stress free.
   */
  template <int dim>
  struct GrowthTensor
  {
    /** Tangential stretch s > 0. */
    double stretch = 1.;

    /** Unit normal N (towards the closest point of the outer surface). */
    Tensor<1, dim> normal;

    /** G = s I (growth in every direction) instead of tangential growth. */
    bool isotropic = false;

    /** G⁻¹ = (1/s) I + (1 - 1/s) N⊗N. */
    Tensor<2, dim>
    inverse() const
    {
      Tensor<2, dim> Gi;
      const double   a = 1. / stretch;
      const double   b = isotropic ? 0. : 1. - a;
      for (unsigned int i = 0; i < dim; ++i)
      {
        Gi[i][i] += a;
        for (unsigned int j = 0; j < dim; ++j)
          Gi[i][j] += b * normal[i] * normal[j];
      }
      return Gi;
    }

    /** G = s I + (1 - s) N⊗N. */
    Tensor<2, dim>
    tensor() const
    {
      Tensor<2, dim> G;
      const double   b = isotropic ? 0. : 1. - stretch;
      for (unsigned int i = 0; i < dim; ++i)
      {
        G[i][i] += stretch;
        for (unsigned int j = 0; j < dim; ++j)
          G[i][j] += b * normal[i] * normal[j];
      }
      return G;
    }

    /** det G = s^(dim-1) (s^dim if isotropic): grown per reference volume. */
    double
    determinant() const
    {
      return std::pow(stretch, isotropic ? dim : dim - 1);
    }
  };
} // namespace sulcus

#endif
