// Beltrami coefficients of piecewise linear maps from the plane, and the
// face matrices (Beltrami, cotangent, uniform) of the linear solves of the
// disk maps.

#include <sulcus/morph/disk_map.h>

#include <algorithm>
#include <cmath>

namespace sulcus
{
  namespace
  {
    /** mu from the first fundamental form of a map from the plane. */
    Complex
    metric_beltrami(const double E, const double F, const double G)
    {
      const double denominator
        = E + G + 2 * std::sqrt(std::max(E * G - F * F, 0.));
      return denominator > 0 ? Complex(E - G, 2 * F) / denominator : 0.;
    }

    /**
     * mu of the piecewise linear map from @p domain to @p target (points
     * of any vector type), face by face: @p rule turns the two partial
     * derivatives f_u, f_v of a triangle's linear map into mu. Triangles of
     * zero area in the domain get 0.
     */
    template <typename Points, typename Rule>
    std::vector<Complex>
    face_beltrami(const Triangles &faces,
                  const PlanarMap &domain,
                  const Points    &target,
                  const Rule      &rule)
    {
      std::vector<Complex> mu(faces.size());
      for (std::size_t f = 0; f < faces.size(); ++f)
      {
        const auto  &t = faces[f];
        const double det
          = signed_area2(domain[t[0]], domain[t[1]], domain[t[2]]);
        if (det == 0)
          continue;
        const Complex e1 = domain[t[1]] - domain[t[0]],
                      e2 = domain[t[2]] - domain[t[0]];
        const auto E1    = target[t[1]] - target[t[0]],
                   E2    = target[t[2]] - target[t[0]];
        mu[f]            = rule((E1 * e2.imag() - E2 * e1.imag()) / det,
                     (E2 * e1.real() - E1 * e2.real()) / det);
      }
      return mu;
    }
  } // namespace



  std::vector<Complex>
  beltrami_coefficients(const Triangles                     &faces,
                        const PlanarMap                     &domain,
                        const std::vector<dealii::Point<3>> &target)
  {
    return face_beltrami(faces,
                         domain,
                         target,
                         [](const dealii::Tensor<1, 3> &fu,
                            const dealii::Tensor<1, 3> &fv) {
                           return metric_beltrami(fu * fu, fu * fv, fv * fv);
                         });
  }



  std::vector<Complex>
  beltrami_coefficients(const Triangles &faces,
                        const PlanarMap &domain,
                        const PlanarMap &target)
  {
    return face_beltrami(faces,
                         domain,
                         target,
                         [](const Complex &fu, const Complex &fv)
                         {
                           const Complex fz = 0.5 * (fu - Complex(0, 1) * fv),
                                         fzbar
                                         = 0.5 * (fu + Complex(0, 1) * fv);
                           return std::abs(fz) > 0 ? fzbar / fz
                                                   : Complex(1e300, 0);
                         });
  }



  std::vector<FaceMatrix>
  beltrami_face_matrices(const Triangles            &faces,
                         const PlanarMap            &domain,
                         const std::vector<Complex> &mu,
                         const double                mu_cap)
  {
    std::vector<FaceMatrix> k(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const auto &t = faces[f];
      Complex     m = mu[f];
      if (std::abs(m) > mu_cap)
        m *= mu_cap / std::abs(m);
      const double rho = m.real(), tau = m.imag();
      const double scale = 1 / (1 - std::norm(m));
      const double a11   = ((rho - 1) * (rho - 1) + tau * tau) * scale,
                   a12   = -2 * tau * scale,
                   a22   = ((rho + 1) * (rho + 1) + tau * tau) * scale;
      const Complex &p0 = domain[t[0]], &p1 = domain[t[1]], &p2 = domain[t[2]];
      const double   area2 = signed_area2(p0, p1, p2);
      if (area2 == 0)
        continue;
      // Gradients of the barycentric coordinates times 2 * signed area.
      const double gx[3]
        = {p1.imag() - p2.imag(), p2.imag() - p0.imag(), p0.imag() - p1.imag()};
      const double gy[3]
        = {p2.real() - p1.real(), p0.real() - p2.real(), p1.real() - p0.real()};
      const auto entry = [&](unsigned int a, unsigned int b)
      {
        return (a11 * gx[a] * gx[b] + a12 * (gx[a] * gy[b] + gy[a] * gx[b])
                + a22 * gy[a] * gy[b])
               / (2 * std::abs(area2));
      };
      k[f] = {{entry(0, 0),
               entry(1, 1),
               entry(2, 2),
               entry(0, 1),
               entry(1, 2),
               entry(2, 0)}};
    }
    return k;
  }



  std::vector<FaceMatrix>
  cotangent_face_matrices(const Triangles                     &faces,
                          const std::vector<dealii::Point<3>> &points)
  {
    std::vector<FaceMatrix> k(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const auto &t = faces[f];
      // Edge vectors opposite each corner; K_ab = e_a . e_b / (4 area).
      const dealii::Tensor<1, 3> e[3] = {points[t[2]] - points[t[1]],
                                         points[t[0]] - points[t[2]],
                                         points[t[1]] - points[t[0]]};
      const double area4              = 2 * cross_product_3d(e[0], e[1]).norm();
      if (area4 == 0)
        continue;
      k[f] = {{e[0] * e[0] / area4,
               e[1] * e[1] / area4,
               e[2] * e[2] / area4,
               e[0] * e[1] / area4,
               e[1] * e[2] / area4,
               e[2] * e[0] / area4}};
    }
    return k;
  }



  std::vector<FaceMatrix>
  uniform_face_matrices(const Triangles &faces)
  {
    return std::vector<FaceMatrix>(faces.size(),
                                   FaceMatrix{{1, 1, 1, -0.5, -0.5, -0.5}});
  }



  double
  signed_area2(const Complex &a, const Complex &b, const Complex &c)
  {
    const Complex u = b - a, v = c - a;
    return u.real() * v.imag() - u.imag() * v.real();
  }
} // namespace sulcus
