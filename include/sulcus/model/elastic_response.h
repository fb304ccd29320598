#ifndef sulcus_model_elastic_response_h
#define sulcus_model_elastic_response_h

#include <sulcus/model/material_points.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/neo_hookean_growth.h>

namespace sulcus
{
  /**
   * The neo-Hookean growth law at material point @p k for the deformation
   * gradient @p F and the growth @p G, with μ(d) and K = (K/μ) μ of
   * @p profile for the thickness @p h, and the point's pre-strain if any
   * (A = F G⁻¹ A₀, energy det G / det A₀ · W(A): G grows the reference
   * along its own surface, then A₀ is undone; doc/theory.md). What the
   * elastic term assembles and what the output and indicators evaluate,
   * in one place.
   */
  template <int dim>
  inline bool
  elastic_response(const MaterialPoints<dim> &points,
                   const unsigned int         k,
                   const GrowthTensor<dim>   &G,
                   const CorticalProfile     &profile,
                   const double               h,
                   const Tensor<2, dim>      &F,
                   const bool                 need_tangent,
                   MaterialResponse<dim>     &out)
  {
    const double mu = profile.shear_modulus(points.geometry(k).distance, h);
    if (!points.has_prestrain())
      return NeoHookeanGrowth<dim>::evaluate(
        F, G, mu, profile.bulk_ratio * mu, need_tangent, out);
    const Tensor<2, dim> &A0 = points.prestrain(k);
    return NeoHookeanGrowth<dim>::evaluate(F,
                                           G.inverse() * A0,
                                           G.determinant() / determinant(A0),
                                           mu,
                                           profile.bulk_ratio * mu,
                                           need_tangent,
                                           out);
  }
} // namespace sulcus

#endif
