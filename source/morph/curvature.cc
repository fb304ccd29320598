#include <sulcus/base/input_error.h>
#include <sulcus/morph/curvature.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace sulcus
{
  namespace
  {
    using Vector = dealii::Tensor<1, 3>;

    /** Principal curvatures from H and K; k1 >= k2. */
    void
    principal_from_mean_gauss(const double H,
                              const double K,
                              double      &k1,
                              double      &k2)
    {
      const double root = std::sqrt(std::max(H * H - K, 0.));
      k1                = H + root;
      k2                = H - root;
    }

    /** Two unit tangents completing @p n to a right-handed frame. */
    std::pair<Vector, Vector>
    tangent_frame(const Vector &n)
    {
      if (n.norm() == 0) // a vertex of zero-area faces only
        return {Vector({1., 0., 0.}), Vector({0., 1., 0.})};
      Vector       axis;
      unsigned int smallest = 0;
      for (unsigned int d = 1; d < 3; ++d)
        if (std::abs(n[d]) < std::abs(n[smallest]))
          smallest = d;
      axis[smallest] = 1;
      Vector t1      = dealii::cross_product_3d(axis, n);
      t1 /= t1.norm();
      return {t1, dealii::cross_product_3d(n, t1)};
    }

    /**
     * Solves the symmetric positive definite system @p a x = @p b of size
     * @p n in place by Cholesky (the normal equations of one jet fit, at most
     * 10 x 10). Returns false if a pivot is not clearly positive, that is,
     * when the neighbourhood does not determine the jet.
     */
    bool
    solve_spd(std::array<double, 100> &a, std::array<double, 10> &b, int n)
    {
      double largest = 0;
      for (int i = 0; i < n; ++i)
        largest = std::max(largest, a[i * n + i]);
      for (int j = 0; j < n; ++j)
      {
        double d = a[j * n + j];
        for (int k = 0; k < j; ++k)
          d -= a[j * n + k] * a[j * n + k];
        if (!(d > 1e-12 * largest))
          return false;
        d            = std::sqrt(d);
        a[j * n + j] = d;
        for (int i = j + 1; i < n; ++i)
        {
          double s = a[i * n + j];
          for (int k = 0; k < j; ++k)
            s -= a[i * n + k] * a[j * n + k];
          a[i * n + j] = s / d;
        }
      }
      for (int i = 0; i < n; ++i)
      {
        double s = b[i];
        for (int k = 0; k < i; ++k)
          s -= a[i * n + k] * b[k];
        b[i] = s / a[i * n + i];
      }
      for (int i = n - 1; i >= 0; --i)
      {
        double s = b[i];
        for (int k = i + 1; k < n; ++k)
          s -= a[k * n + i] * b[k];
        b[i] = s / a[i * n + i];
      }
      return true;
    }

    /**
     * The normal equations of the least-squares fit of a height function of
     * degree @p order (6 or 10 terms x^a y^b) to the points @p hood, in the
     * frame (t1, t2, n) at @p p with lengths divided by @p scale. An entry of
     * the matrix is a moment sum(x^(a+a') y^(b+b')), so the points are
     * summed into the 15 or 28 moments of degree up to 2 @p order, and the
     * heights into the moments sum(z x^a y^b): about half the
     * multiplications of summing the outer products of the rows, and two
     * points go through each multiplication at once (the fits are most of
     * the curvature time).
     */
    /** Two doubles in one register (GCC and Clang vector extension). */
    using Pair = double __attribute__((vector_size(16)));

    template <int order>
    void
    normal_equations(const TriangleMesh              &mesh,
                     const std::vector<unsigned int> &hood,
                     const dealii::Point<3>          &p,
                     const Vector                    &t1,
                     const Vector                    &t2,
                     const Vector                    &n,
                     const double                     scale,
                     std::array<double, 100>         &ata,
                     std::array<double, 10>          &atb)
    {
      constexpr int degree = 2 * order;
      constexpr int terms  = order == 2 ? 6 : 10;
      // Exponents (a, b) of the terms, in the order of the coefficients.
      constexpr int a[10] = {0, 1, 0, 2, 1, 0, 3, 2, 1, 0};
      constexpr int b[10] = {0, 0, 1, 0, 1, 2, 0, 1, 2, 3};
      // Two points at a time, one in each lane of the sums (the lanes are
      // added at the end; an odd point out pairs with a point of weight 0).
      Pair         moment[degree + 1][degree + 1] = {};
      Pair         height[order + 1][order + 1]   = {};
      const double inverse                        = 1 / scale;
      const auto   local = [&](const std::size_t k, double &x, double &y)
      {
        const Vector q = mesh.vertex(hood[k]) - p;
        x              = (q * t1) * inverse;
        y              = (q * t2) * inverse;
        return (q * n) * inverse;
      };
      for (std::size_t k = 0; k < hood.size(); k += 2)
      {
        Pair x, y, z, w = {1., 1.};
        z[0] = local(k, x[0], y[0]);
        if (k + 1 < hood.size())
          z[1] = local(k + 1, x[1], y[1]);
        else
          x[1] = y[1] = z[1] = w[1] = 0;
        Pair xp[degree + 1], yp[degree + 1];
        xp[0] = w;
        yp[0] = Pair{1., 1.};
        for (int i = 1; i <= degree; ++i)
          xp[i] = xp[i - 1] * x, yp[i] = yp[i - 1] * y;
        for (int i = 0; i <= degree; ++i)
          for (int j = 0; i + j <= degree; ++j)
            moment[i][j] += xp[i] * yp[j];
        for (int i = 0; i <= order; ++i)
          for (int j = 0; i + j <= order; ++j)
            height[i][j] += z * xp[i] * yp[j];
      }
      for (int i = 0; i < terms; ++i)
      {
        for (int j = 0; j < terms; ++j)
        {
          const Pair &m      = moment[a[i] + a[j]][b[i] + b[j]];
          ata[i * terms + j] = m[0] + m[1];
        }
        atb[i] = height[a[i]][b[i]][0] + height[a[i]][b[i]][1];
      }
    }

    struct JetResult
    {
      double H, K, k1, k2;
      Vector d1, d2;
    };

    /**
     * Fits z = sum c_ab x^a y^b (a + b <= @p order) to the points
     * @p neighbourhood of @p mesh in the frame (t1, t2, n) at vertex @p v
     * with unit normal @p n,
     * and evaluates the curvature of the graph at the origin. Coordinates
     * are scaled by the neighbourhood radius so that the normal equations
     * are well conditioned at every mesh size.
     */
    bool
    fit_jet(const TriangleMesh              &mesh,
            const unsigned int               v,
            const Vector                    &n,
            const std::vector<unsigned int> &neighbourhood,
            const int                        order,
            JetResult                       &result)
    {
      const int n_terms = (order == 2) ? 6 : 10;
      if (int(neighbourhood.size()) < n_terms)
        return false;
      if (n.norm() == 0)
        return false;
      const auto [t1, t2] = tangent_frame(n);
      const auto &p       = mesh.vertex(v);

      double scale = 0;
      for (const unsigned int w : neighbourhood)
      {
        const Vector q = mesh.vertex(w) - p;
        const double x = q * t1, y = q * t2;
        scale = std::max(scale, x * x + y * y);
      }
      if (scale == 0)
        return false;
      scale = std::sqrt(scale);

      std::array<double, 100> ata{};
      std::array<double, 10>  atb{};
      if (order == 2)
        normal_equations<2>(mesh, neighbourhood, p, t1, t2, n, scale, ata, atb);
      else
        normal_equations<3>(mesh, neighbourhood, p, t1, t2, n, scale, ata, atb);
      if (!solve_spd(ata, atb, n_terms))
        return false;

      // Derivatives of z(x, y) in unscaled coordinates at the origin.
      const double fx = atb[1], fy = atb[2];
      const double fxx = 2 * atb[3] / scale, fxy = atb[4] / scale,
                   fyy = 2 * atb[5] / scale;
      const double E = 1 + fx * fx, F = fx * fy, G = 1 + fy * fy;
      const double W = std::sqrt(1 + fx * fx + fy * fy);
      const double L = fxx / W, M = fxy / W, N = fyy / W;
      const double det_I = E * G - F * F;

      // Curvatures of the graph with respect to its upward normal; the
      // upward normal is the outward vertex normal, and a convex surface
      // bends away from it, so the convex-positive values change sign.
      result.K = (L * N - M * M) / det_I;
      result.H = -(E * N - 2 * F * M + G * L) / (2 * det_I);
      principal_from_mean_gauss(result.H, result.K, result.k1, result.k2);

      // Principal direction: eigenvector of the Weingarten map I^-1 II for
      // the eigenvalue -k1, mapped to the tangent plane of the graph.
      const double s00 = (G * L - F * M) / det_I, s01 = (G * M - F * N) / det_I,
                   s10 = (E * M - F * L) / det_I, s11 = (E * N - F * M) / det_I;
      const double lambda = -result.k1;
      double       a = s01, b = lambda - s00;
      if (a * a + b * b < (lambda - s11) * (lambda - s11) + s10 * s10)
      {
        a = lambda - s11;
        b = s10;
      }
      const Vector graph_normal = (n - fx * t1 - fy * t2) / W;
      Vector       d1           = a * (t1 + fx * n) + b * (t2 + fy * n);
      if (d1.norm() < 1e-14 * (std::abs(a) + std::abs(b) + 1e-300)
          || d1.norm() == 0)
        d1 = t1; // umbilic: every direction is principal
      d1 /= d1.norm();
      result.d1 = d1;
      result.d2 = dealii::cross_product_3d(graph_normal, d1);
      result.d2 /= result.d2.norm();
      return true;
    }

    void
    jet_curvature(const TriangleMesh     &mesh,
                  const CurvatureOptions &options,
                  CurvatureField         &field)
    {
      const int order = (options.method == CurvatureMethod::jet3) ? 3 : 2;
      const unsigned int        nv = mesh.n_vertices();
      std::vector<unsigned int> hood;
      std::vector<char>         marker(nv, 0);
      field.direction1.resize(nv);
      field.direction2.resize(nv);
      for (unsigned int v = 0; v < nv; ++v)
      {
        const Vector normal = mesh.vertex_normal(v);
        JetResult    r{};
        bool         ok = false;
        if (options.radius > 0)
        {
          mesh.collect_radius(v, options.radius, hood, marker);
          ok = fit_jet(mesh, v, normal, hood, order, r);
        }
        // Too few points (boundaries, tiny meshes): widen by rings, then
        // drop to a lower degree, before giving up on the vertex.
        for (unsigned int rings = options.rings;
             !ok && rings <= options.rings + 2;
             ++rings)
        {
          mesh.collect_rings(v, rings, hood, marker);
          ok = fit_jet(mesh, v, normal, hood, order, r);
        }
        if (!ok && order == 3)
          ok = fit_jet(mesh, v, normal, hood, 2, r);
        if (!ok)
        {
          ++field.reduced_fits;
          r                    = JetResult{};
          std::tie(r.d1, r.d2) = tangent_frame(normal);
        }
        field.mean[v]       = r.H;
        field.gauss[v]      = r.K;
        field.k1[v]         = r.k1;
        field.k2[v]         = r.k2;
        field.direction1[v] = r.d1;
        field.direction2[v] = r.d2;
      }
    }

    /** Meyer, Desbrun, Schroeder and Barr (2003), with the mixed area. */
    void
    cotangent_curvature(const TriangleMesh &mesh, CurvatureField &field)
    {
      const unsigned int  nv = mesh.n_vertices();
      std::vector<Vector> laplace(nv);
      std::vector<double> area(nv, 0.), angle_sum(nv, 0.);
      for (unsigned int f = 0; f < mesh.n_faces(); ++f)
      {
        const auto  &t          = mesh.face(f);
        const double twice_area = mesh.face_area_normal(f).norm();
        if (twice_area == 0)
          continue;
        std::array<double, 3> cot, angle;
        for (unsigned int i = 0; i < 3; ++i)
        {
          const Vector a = mesh.vertex(t[(i + 1) % 3]) - mesh.vertex(t[i]);
          const Vector b = mesh.vertex(t[(i + 2) % 3]) - mesh.vertex(t[i]);
          cot[i]         = (a * b) / twice_area;
          angle[i]       = std::atan2(twice_area, a * b);
        }
        for (unsigned int i = 0; i < 3; ++i)
        {
          const unsigned int j = t[(i + 1) % 3], k = t[(i + 2) % 3];
          const Vector       e = mesh.vertex(k) - mesh.vertex(j);
          laplace[j] += 0.5 * cot[i] * e;
          laplace[k] -= 0.5 * cot[i] * e;
          angle_sum[t[i]] += angle[i];
        }
        const bool obtuse
          = std::max({angle[0], angle[1], angle[2]}) > 0.5 * M_PI;
        for (unsigned int i = 0; i < 3; ++i)
        {
          const unsigned int j = (i + 1) % 3, k = (i + 2) % 3;
          if (!obtuse)
            area[t[i]]
              += (mesh.vertex(t[i]).distance_square(mesh.vertex(t[j])) * cot[k]
                  + mesh.vertex(t[i]).distance_square(mesh.vertex(t[k]))
                      * cot[j])
                 / 8.;
          else
            area[t[i]] += twice_area / ((angle[i] > 0.5 * M_PI) ? 4. : 8.);
        }
      }
      for (unsigned int v = 0; v < nv; ++v)
      {
        if (area[v] <= 0)
        {
          ++field.reduced_fits;
          continue;
        }
        // Laplace-Beltrami of the position is -2 H n with outward n.
        field.mean[v] = -(laplace[v] / area[v]) * mesh.vertex_normal(v) / 2.;
        const double full = mesh.on_boundary(v) ? M_PI : 2 * M_PI;
        field.gauss[v]    = (full - angle_sum[v]) / area[v];
        principal_from_mean_gauss(field.mean[v],
                                  field.gauss[v],
                                  field.k1[v],
                                  field.k2[v]);
      }
    }
  } // namespace



  CurvatureMethod
  parse_curvature_method(const std::string &name)
  {
    if (name == "jet2")
      return CurvatureMethod::jet2;
    if (name == "jet3")
      return CurvatureMethod::jet3;
    if (name == "cotangent")
      return CurvatureMethod::cotangent;
    throw InputError("<command line>",
                     0,
                     "unknown curvature method '" + name
                       + "' (known: jet2, jet3, cotangent)");
  }



  std::string
  curvature_method_name(const CurvatureMethod method)
  {
    switch (method)
    {
      case CurvatureMethod::jet2:
        return "jet2";
      case CurvatureMethod::jet3:
        return "jet3";
      case CurvatureMethod::cotangent:
        return "cotangent";
    }
    return "";
  }



  double
  shape_index(const double mean, const double gauss)
  {
    return (2. / M_PI)
           * std::atan2(mean, std::sqrt(std::max(mean * mean - gauss, 0.)));
  }



  double
  CurvatureField::shape_index(const unsigned int v) const
  {
    return sulcus::shape_index(mean[v], gauss[v]);
  }



  double
  CurvatureField::curvedness(const unsigned int v) const
  {
    return std::sqrt(0.5 * (k1[v] * k1[v] + k2[v] * k2[v]));
  }



  CurvatureField
  estimate_curvature(const TriangleMesh &mesh, const CurvatureOptions &options)
  {
    CurvatureField     field;
    const unsigned int nv = mesh.n_vertices();
    field.mean.assign(nv, 0.);
    field.gauss.assign(nv, 0.);
    field.k1.assign(nv, 0.);
    field.k2.assign(nv, 0.);
    if (options.method == CurvatureMethod::cotangent)
      cotangent_curvature(mesh, field);
    else
      jet_curvature(mesh, options, field);
    // A flat patch comes out with curvatures of round-off size, and SI,
    // which does not depend on the scale, would then classify the noise:
    // curvatures below 1e-8 of the surface's inverse extent are flat.
    if (nv > 0)
    {
      const auto   box    = mesh.bounding_box();
      const double extent = (box.second - box.first).norm();
      const double flat   = extent > 0 ? 1e-8 / extent : 0;
      for (unsigned int v = 0; v < nv; ++v)
        if (std::abs(field.k1[v]) < flat && std::abs(field.k2[v]) < flat)
          field.mean[v] = field.gauss[v] = field.k1[v] = field.k2[v] = 0;
    }
    return field;
  }
} // namespace sulcus
