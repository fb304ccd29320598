#include <deal.II/base/tensor.h>

#include <sulcus/morph/geodesic_depth.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace sulcus
{
  namespace
  {
    using dealii::Point;
    using dealii::Tensor;

    /**
     * The arrival time at @p c of the plane front of unit speed that passes
     * @p a at time @p ta and @p b at @p tb, if it reaches c from inside the
     * triangle (its ray to c lies between the edges c–a and c–b); otherwise
     * infinity. With e1 = a − c, e2 = b − c and the Gram matrix G of
     * (e1, e2), the front's gradient g = y1 e1 + y2 e2 has
     * G y = (ta − T, tb − T) and |g| = 1, a quadratic in T; the ray comes
     * from inside when both y are negative.
     */
    double
    front_arrival(const Point<3> &a,
                  const Point<3> &b,
                  const Point<3> &c,
                  const double    ta,
                  const double    tb)
    {
      const Tensor<1, 3> e1 = a - c, e2 = b - c;
      const double       g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
      const double       det = g11 * g22 - g12 * g12;
      const double       inf = std::numeric_limits<double>::infinity();
      if (!(det > 1e-14 * g11 * g22))
        return inf;
      // Q = G^-1.
      const double q11 = g22 / det, q12 = -g12 / det, q22 = g11 / det;
      const double s1 = q11 + q12, s2 = q12 + q22;
      const double A    = s1 + s2;
      const double B    = s1 * ta + s2 * tb;
      const double C    = q11 * ta * ta + 2 * q12 * ta * tb + q22 * tb * tb - 1;
      const double disc = B * B - A * C;
      if (!(A > 0) || disc < 0)
        return inf;
      const double T  = (B + std::sqrt(disc)) / A;
      const double y1 = q11 * (ta - T) + q12 * (tb - T);
      const double y2 = q12 * (ta - T) + q22 * (tb - T);
      return (y1 <= 0 && y2 <= 0) ? T : inf;
    }
  } // namespace



  std::vector<double>
  geodesic_depth(const TriangleMesh        &mesh,
                 const std::vector<double> &euclidean,
                 const double               band)
  {
    const unsigned int  n   = mesh.n_vertices();
    const double        inf = std::numeric_limits<double>::infinity();
    std::vector<double> depth(n, inf);
    std::vector<char>   accepted(n, 0);
    using Entry = std::pair<double, unsigned int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
    const auto offer = [&](const unsigned int v, const double t)
    {
      if (t < depth[v])
      {
        depth[v] = t;
        front.emplace(t, v);
      }
    };
    for (unsigned int v = 0; v < n; ++v)
      if (euclidean[v] <= band)
        offer(v, euclidean[v]);

    const auto march = [&]()
    {
      while (!front.empty())
      {
        const auto [t, v] = front.top();
        front.pop();
        if (accepted[v] || t > depth[v])
          continue;
        accepted[v]              = 1;
        const auto [first, last] = mesh.vertex_faces(v);
        for (const unsigned int *f = first; f != last; ++f)
        {
          const auto &tri = mesh.face(*f);
          for (unsigned int i = 0; i < 3; ++i)
          {
            const unsigned int c = tri[i];
            if (accepted[c])
              continue;
            const unsigned int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
            // Only updates that involve v are new.
            double best = mesh.vertex(c).distance(mesh.vertex(v)) + t;
            const unsigned int other = (a == v) ? b : a;
            if (accepted[other])
              best = std::min(best,
                              front_arrival(mesh.vertex(v),
                                            mesh.vertex(other),
                                            mesh.vertex(c),
                                            t,
                                            depth[other]));
            offer(c, best);
          }
        }
      }
    };
    march();

    // Components the band does not reach start at their shallowest vertex.
    std::vector<char> seen(n, 0);
    for (unsigned int v = 0; v < n; ++v)
      if (!accepted[v])
      {
        unsigned int              shallowest = v;
        std::vector<unsigned int> stack{v};
        seen[v] = 1;
        while (!stack.empty())
        {
          const unsigned int w = stack.back();
          stack.pop_back();
          if (euclidean[w] < euclidean[shallowest])
            shallowest = w;
          const auto [first, last] = mesh.neighbours(w);
          for (const unsigned int *u = first; u != last; ++u)
            if (!seen[*u])
            {
              seen[*u] = 1;
              stack.push_back(*u);
            }
        }
        offer(shallowest, euclidean[shallowest]);
        march();
      }
    return depth;
  }
} // namespace sulcus
