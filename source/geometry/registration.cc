#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <sulcus/geometry/registration.h>
#include <sulcus/geometry/surface_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sulcus
{
  template <int dim>
  double
  Placement<dim>::angle() const
  {
    // The trace of a rotation is 1 + 2 cos θ in 3D and 2 cos θ in 2D.
    const double c
      = dim == 3 ? (trace(rotation) - 1.) / 2. : trace(rotation) / 2.;
    return std::acos(std::clamp(c, -1., 1.)) * 180. / M_PI;
  }



  template <int dim>
  std::vector<double>
  Placement<dim>::to_numbers() const
  {
    std::vector<double> numbers{scale};
    for (unsigned int i = 0; i < dim; ++i)
    {
      numbers.push_back(shift[i]);
      for (unsigned int j = 0; j < dim; ++j)
        numbers.push_back(rotation[i][j]);
    }
    return numbers;
  }



  template <int dim>
  Placement<dim>
  Placement<dim>::from_numbers(const std::vector<double> &numbers)
  {
    AssertThrow(numbers.size() == 1 + dim * (dim + 1),
                ExcMessage("a placement has 1 + dim (dim + 1) numbers"));
    Placement    p;
    unsigned int k = 0;
    p.scale        = numbers[k++];
    for (unsigned int i = 0; i < dim; ++i)
    {
      p.shift[i] = numbers[k++];
      for (unsigned int j = 0; j < dim; ++j)
        p.rotation[i][j] = numbers[k++];
    }
    return p;
  }



  namespace
  {
    /** Length of a segment, area of a triangle. */
    template <int dim>
    double
    simplex_size(const std::array<Point<dim>, dim> &s)
    {
      if constexpr (dim == 2)
        return s[0].distance(s[1]);
      else
        return cross_product_3d(s[1] - s[0], s[2] - s[0]).norm() / 2.;
    }

    /**
     * The centroid of a surface and its second moments about it per unit
     * size, each simplex's size lumped onto its corners.
     */
    template <int dim>
    std::pair<Point<dim>, SymmetricTensor<2, dim>>
    surface_moments(const SurfaceDistance<dim> &target)
    {
      double                  size = 0.;
      Tensor<1, dim>          first;
      SymmetricTensor<2, dim> second;
      for (const auto &s : target.simplices())
      {
        const double w = simplex_size<dim>(s) / dim;
        for (const auto &p : s)
        {
          size += w;
          first += w * p;
          second += w * symmetrize(outer_product(p, p));
        }
      }
      const Point<dim> c(first / size);
      return {c, second / size - symmetrize(outer_product(c, c))};
    }

    /**
     * The rotation R of det 1 that maximises tr(R^T C), C the
     * cross-covariance (Umeyama's SVD solution), and tr(D S) for the scale.
     */
    template <int dim>
    std::pair<Tensor<2, dim>, double>
    best_rotation(const Tensor<2, dim> &C)
    {
      LAPACKFullMatrix<double> m(dim, dim);
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          m(i, j) = C[i][j];
      m.compute_svd();
      const auto    &U = m.get_svd_u();
      const auto    &V = m.get_svd_vt();
      Tensor<2, dim> u, vt;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
        {
          u[i][j]  = U(i, j);
          vt[i][j] = V(i, j);
        }
      // Exclude the reflection: flip the weakest direction if need be.
      const double   sign = determinant(u) * determinant(vt) < 0. ? -1. : 1.;
      Tensor<2, dim> s    = unit_symmetric_tensor<dim>();
      s[dim - 1][dim - 1] = sign;
      double trace_ds     = 0.;
      for (unsigned int i = 0; i < dim; ++i)
        trace_ds += m.singular_value(i) * s[i][i];
      return {u * s * vt, trace_ds};
    }
  } // namespace



  namespace
  {
    /** The proper rotations that take the principal axes of @p a onto
     * those of @p b, each axis either way. */
    template <int dim>
    std::vector<Tensor<2, dim>>
    axis_alignments(const SymmetricTensor<2, dim> &a,
                    const SymmetricTensor<2, dim> &b)
    {
      const auto                  ea = eigenvectors(a), eb = eigenvectors(b);
      std::vector<Tensor<2, dim>> result;
      for (unsigned int signs = 0; signs < (1u << dim); ++signs)
      {
        Tensor<2, dim> R;
        for (unsigned int k = 0; k < dim; ++k)
          R += ((signs >> k) & 1 ? -1. : 1.)
               * outer_product(eb[k].second, ea[k].second);
        if (determinant(R) > 0.)
          result.push_back(R);
      }
      return result;
    }
  } // namespace



  template <int dim>
  Placement<dim>
  fit_placement(const std::vector<Point<dim>>      &points,
                const SurfaceDistance<dim>         &target,
                const bool                          scale,
                const std::optional<SymmetryPlane> &plane,
                FitReport                          &report,
                const unsigned int                  max_iterations)
  {
    AssertThrow(!points.empty(), ExcMessage("no points to place"));
    const double n = points.size();
    Point<dim>   x_mean;
    for (const auto &x : points)
      x_mean += x / n;
    SymmetricTensor<2, dim> x_moments;
    for (const auto &x : points)
      x_moments += symmetrize(outer_product(x - x_mean, x - x_mean)) / n;
    const double x_spread = trace(x_moments);

    // The closest points of the placed points and their rms distance.
    const auto project
      = [&](const Placement<dim> &p, std::vector<Point<dim>> &y)
    {
      double sum = 0.;
      y.resize(points.size());
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        const Point<dim> x = p(points[i]);
        y[i]               = target.closest_point(x);
        sum += (y[i] - x).norm_square() / n;
      }
      return std::sqrt(sum);
    };

    // Closest-point iterations from @p placement, at most @p iterations.
    std::vector<Point<dim>> closest, next_closest;
    const auto              iterate
      = [&](Placement<dim> &placement, const unsigned int iterations)
    {
      double       last    = project(placement, closest);
      unsigned int done    = 0;
      bool         settled = false;
      for (; done < iterations && !settled; ++done)
      {
        Point<dim> y_mean;
        for (const auto &y : closest)
          y_mean += y / n;
        Tensor<2, dim> C;
        double         along = 0.;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
          const Tensor<1, dim> dx = points[i] - x_mean,
                               dy = closest[i] - y_mean;
          C += outer_product(dy, dx) / n;
          along += dx * dy / n;
        }
        Placement<dim> next;
        if (plane)
        {
          next.scale = scale ? along / x_spread : 1.;
          next.shift = y_mean - next.scale * x_mean;
          // The plane x_a = p onto itself.
          next.shift[plane->axis] = plane->position * (1. - next.scale);
        }
        else
        {
          const auto [R, trace_ds] = best_rotation(C);
          next.rotation            = R;
          next.scale               = scale ? trace_ds / x_spread : 1.;
          next.shift = y_mean - next.scale * (next.rotation * x_mean);
        }
        // Each iteration can only lower the mismatch (closest points,
        // then the best transform for them); stop once it no longer does.
        const double now = project(next, next_closest);
        settled          = now >= last - 1e-12 * std::max(last, 1e-300);
        if (now <= last)
        {
          placement = next;
          last      = now;
          std::swap(closest, next_closest);
        }
      }
      return std::make_tuple(last, done, settled);
    };

    // Starts: the centroids matched, and (but for a half brain) each
    // alignment of the principal axes, the scale matched too if asked.
    const auto [y_mean, y_moments] = surface_moments(target);
    std::vector<Placement<dim>> starts(1);
    if (!plane)
      for (const auto &R : axis_alignments(x_moments, y_moments))
      {
        starts.emplace_back();
        starts.back().rotation = R;
      }
    for (auto &start : starts)
    {
      if (scale)
        start.scale = std::sqrt(trace(y_moments) / x_spread);
      start.shift = y_mean - start.scale * (start.rotation * x_mean);
      if (plane)
        start.shift[plane->axis] = plane->position * (1. - start.scale);
    }
    report            = FitReport();
    report.n_points   = points.size();
    report.rms_before = project(Placement<dim>(), closest);
    // A few iterations from each start; the best goes on.
    Placement<dim> best;
    double         best_rms = std::numeric_limits<double>::max();
    for (auto &start : starts)
    {
      const double rms = std::get<0>(iterate(start, 10));
      if (rms < best_rms)
      {
        best_rms = rms;
        best     = start;
      }
    }
    const auto [rms, iterations, settled] = iterate(best, max_iterations);
    report.rms_after                      = rms;
    report.iterations                     = 10 + iterations;
    report.converged                      = settled;
    return best;
  }



  template struct Placement<2>;
  template struct Placement<3>;
  template Placement<2>
  fit_placement(const std::vector<Point<2>> &,
                const SurfaceDistance<2> &,
                bool,
                const std::optional<SymmetryPlane> &,
                FitReport &,
                unsigned int);
  template Placement<3>
  fit_placement(const std::vector<Point<3>> &,
                const SurfaceDistance<3> &,
                bool,
                const std::optional<SymmetryPlane> &,
                FitReport &,
                unsigned int);
} // namespace sulcus
