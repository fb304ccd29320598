#ifndef sulcus_base_nelder_mead_h
#define sulcus_base_nelder_mead_h

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace sulcus
{
  /**
   * Minimises @p f over R^n by the Nelder-Mead simplex method (standard
   * coefficients 1, 2, 1/2, 1/2), starting from @p x0 with a simplex of
   * edge @p step. Used for the few-parameter fits of the disk maps (Möbius
   * centre, landmark alignment), whose objectives are cheap, continuous
   * and not differentiable everywhere (|log| of area ratios). Stops after
   * @p max_evaluations or when the simplex's values agree to @p tolerance.
   * Returns the best point; @p best_value receives its value.
   */
  template <std::size_t n>
  std::array<double, n>
  nelder_mead(const std::function<double(const std::array<double, n> &)> &f,
              const std::array<double, n>                                &x0,
              const double                                                step,
              const unsigned int max_evaluations,
              const double       tolerance,
              double            &best_value)
  {
    using Point = std::array<double, n>;
    std::array<Point, n + 1>  x;
    std::array<double, n + 1> fx;
    for (std::size_t i = 0; i <= n; ++i)
    {
      x[i] = x0;
      if (i > 0)
        x[i][i - 1] += step;
      fx[i] = f(x[i]);
    }
    unsigned int evaluations = n + 1;
    const auto   along       = [](const Point &a, const Point &b, double t)
    {
      Point p;
      for (std::size_t k = 0; k < n; ++k)
        p[k] = a[k] + t * (b[k] - a[k]);
      return p;
    };
    while (evaluations < max_evaluations)
    {
      std::array<std::size_t, n + 1> order;
      for (std::size_t i = 0; i <= n; ++i)
        order[i] = i;
      std::sort(order.begin(),
                order.end(),
                [&](auto a, auto b) { return fx[a] < fx[b]; });
      const std::size_t best = order[0], worst = order[n],
                        second = order[n - 1];
      if (std::abs(fx[worst] - fx[best])
          <= tolerance * (std::abs(fx[best]) + 1e-300))
        break;
      Point centroid{};
      for (std::size_t i = 0; i <= n; ++i)
        if (i != worst)
          for (std::size_t k = 0; k < n; ++k)
            centroid[k] += x[i][k] / n;
      const Point  reflected = along(centroid, x[worst], -1);
      const double fr        = f(reflected);
      ++evaluations;
      if (fr < fx[best])
      {
        const Point  expanded = along(centroid, x[worst], -2);
        const double fe       = f(expanded);
        ++evaluations;
        if (fe < fr)
          x[worst] = expanded, fx[worst] = fe;
        else
          x[worst] = reflected, fx[worst] = fr;
        continue;
      }
      if (fr < fx[second])
      {
        x[worst] = reflected, fx[worst] = fr;
        continue;
      }
      const Point  contracted = fr < fx[worst] ? along(centroid, reflected, 0.5)
                                               : along(centroid, x[worst], 0.5);
      const double fc         = f(contracted);
      ++evaluations;
      if (fc < std::min(fr, fx[worst]))
      {
        x[worst] = contracted, fx[worst] = fc;
        continue;
      }
      for (std::size_t i = 0; i <= n; ++i)
        if (i != best)
        {
          x[i]  = along(x[best], x[i], 0.5);
          fx[i] = f(x[i]);
          ++evaluations;
        }
    }
    const std::size_t best
      = std::min_element(fx.begin(), fx.end()) - fx.begin();
    best_value = fx[best];
    return x[best];
  }
} // namespace sulcus

#endif
