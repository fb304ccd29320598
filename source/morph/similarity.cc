#include <sulcus/base/input_error.h>
#include <sulcus/morph/similarity.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sulcus
{
  PlanarLocator::PlanarLocator(const Triangles &faces, const PlanarMap &z)
      : faces(faces)
      , z(z)
  {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const auto &w : z)
    {
      x0 = std::min(x0, w.real()), x1 = std::max(x1, w.real());
      y0 = std::min(y0, w.imag()), y1 = std::max(y1, w.imag());
    }
    const double extent = std::max({x1 - x0, y1 - y0, 1e-300});
    lower               = Complex(x0, y0);
    const double n      = std::max(1., std::sqrt(double(faces.size())));
    cell                = extent / n * 1.000001;
    nx                  = std::max(1u, unsigned(std::ceil((x1 - x0) / cell)));
    ny                  = std::max(1u, unsigned(std::ceil((y1 - y0) / cell)));
    const auto range    = [&](const auto   &t,
                           unsigned int &i0,
                           unsigned int &i1,
                           unsigned int &j0,
                           unsigned int &j1)
    {
      double a = 1e300, b = -1e300, c = 1e300, d = -1e300;
      for (const unsigned int v : t)
      {
        const Complex q = (z[v] - lower) / cell;
        a = std::min(a, q.real()), b = std::max(b, q.real());
        c = std::min(c, q.imag()), d = std::max(d, q.imag());
      }
      i0 = std::min<unsigned>(std::max(0., a), nx - 1);
      i1 = std::min<unsigned>(std::max(0., b), nx - 1);
      j0 = std::min<unsigned>(std::max(0., c), ny - 1);
      j1 = std::min<unsigned>(std::max(0., d), ny - 1);
    };
    start.assign(nx * ny + 1, 0);
    for (const auto &t : faces)
    {
      unsigned int i0, i1, j0, j1;
      range(t, i0, i1, j0, j1);
      for (unsigned int j = j0; j <= j1; ++j)
        for (unsigned int i = i0; i <= i1; ++i)
          ++start[j * nx + i + 1];
    }
    for (unsigned int c = 0; c < nx * ny; ++c)
      start[c + 1] += start[c];
    items.resize(start.back());
    std::vector<unsigned int> fill(start.begin(), start.end() - 1);
    for (unsigned int f = 0; f < faces.size(); ++f)
    {
      unsigned int i0, i1, j0, j1;
      range(faces[f], i0, i1, j0, j1);
      for (unsigned int j = j0; j <= j1; ++j)
        for (unsigned int i = i0; i <= i1; ++i)
          items[fill[j * nx + i]++] = f;
    }
  }



  double
  PlanarLocator::distance_to(const unsigned int     f,
                             const Complex         &p,
                             std::array<double, 3> &l) const
  {
    const Complex &a = z[faces[f][0]], &b = z[faces[f][1]], &c = z[faces[f][2]];
    const double   area = signed_area2(a, b, c);
    if (area != 0)
    {
      l[0] = signed_area2(p, b, c) / area;
      l[1] = signed_area2(a, p, c) / area;
      l[2] = 1 - l[0] - l[1];
      if (l[0] >= 0 && l[1] >= 0 && l[2] >= 0)
        return 0;
    }
    // Outside: the nearest point on one of the three edges.
    double best = 1e300;
    for (unsigned int e = 0; e < 3; ++e)
    {
      const Complex &u = z[faces[f][e]], &v = z[faces[f][(e + 1) % 3]];
      const double   length2 = std::norm(v - u);
      const double   t
        = length2 > 0
            ? std::clamp(((p - u) * std::conj(v - u)).real() / length2, 0., 1.)
            : 0.;
      const double d = std::norm(p - (u + t * (v - u)));
      if (d < best)
      {
        best           = d;
        l              = {{0, 0, 0}};
        l[e]           = 1 - t;
        l[(e + 1) % 3] = t;
      }
    }
    return best;
  }



  std::pair<unsigned int, std::array<double, 3>>
  PlanarLocator::locate(const Complex &p) const
  {
    const Complex q = (p - lower) / cell;
    const int     i = std::clamp(int(std::floor(q.real())), 0, int(nx) - 1),
              j     = std::clamp(int(std::floor(q.imag())), 0, int(ny) - 1);
    unsigned int          best          = 0;
    double                best_distance = 1e300;
    std::array<double, 3> l, best_l{{1, 0, 0}};
    // Rings of buckets around the point's, until no closer triangle can be.
    for (int ring = 0; ring <= int(std::max(nx, ny)); ++ring)
    {
      for (int jj = j - ring; jj <= j + ring; ++jj)
        for (int ii = i - ring; ii <= i + ring; ++ii)
        {
          if (std::max(std::abs(ii - i), std::abs(jj - j)) != ring || ii < 0
              || jj < 0 || ii >= int(nx) || jj >= int(ny))
            continue;
          for (unsigned int k = start[jj * nx + ii];
               k < start[jj * nx + ii + 1];
               ++k)
          {
            const double d = distance_to(items[k], p, l);
            if (d < best_distance)
            {
              best_distance = d, best = items[k], best_l = l;
              if (d == 0)
                return {best, best_l};
            }
          }
        }
      // A triangle found in ring r is within (r + 1) cells of p; any
      // triangle in ring r + 1 or further is at least r cells away.
      if (best_distance < 1e300 && std::sqrt(best_distance) <= ring * cell)
        break;
    }
    return {best, best_l};
  }



  Interpolation
  parse_interpolation(const std::string &name)
  {
    if (name == "barycentric")
      return Interpolation::barycentric;
    if (name == "nearest")
      return Interpolation::nearest;
    throw InputError("<command line>",
                     0,
                     "unknown interpolation '" + name
                       + "' (known: barycentric, nearest)");
  }



  std::vector<double>
  interpolate_field(const PlanarLocator       &locator,
                    const Triangles           &faces,
                    const std::vector<double> &field,
                    const PlanarMap           &at,
                    const Interpolation        interpolation)
  {
    std::vector<double> values(at.size());
    for (std::size_t k = 0; k < at.size(); ++k)
    {
      const auto [f, l]    = locator.locate(at[k]);
      const auto        &t = faces[f];
      const unsigned int corner
        = std::max_element(l.begin(), l.end()) - l.begin();
      // At a vertex (to round-off) its value is taken exactly, so that a
      // surface compared with itself scores exactly 1.
      if (interpolation == Interpolation::nearest || l[corner] > 1 - 1e-12)
        values[k] = field[t[corner]];
      else
        values[k]
          = l[0] * field[t[0]] + l[1] * field[t[1]] + l[2] * field[t[2]];
    }
    return values;
  }



  SimilarityIndices
  similarity_indices(const std::vector<double> &a, const std::vector<double> &b)
  {
    SimilarityIndices s;
    double            sum1 = 0, sum2 = 0, worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
      const double d = std::abs(a[k] - b[k]);
      sum1 += d, sum2 += d * d, worst = std::max(worst, d);
    }
    const double m = a.size();
    s.p1           = 1 - sum1 / (2 * m);
    s.p2           = 1 - std::sqrt(sum2) / (2 * std::sqrt(m));
    s.pinf         = 1 - worst / 2;
    double mean_a = 0, mean_b = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      mean_a += a[k] / m, mean_b += b[k] / m;
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
      ab += (a[k] - mean_a) * (b[k] - mean_b);
      aa += (a[k] - mean_a) * (a[k] - mean_a);
      bb += (b[k] - mean_b) * (b[k] - mean_b);
    }
    s.r = aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
    return s;
  }



  std::vector<SimilarityIndices>
  null_samples(const PlanarLocator       &locator,
               const Triangles           &faces,
               const std::vector<double> &field_b,
               const std::vector<double> &field_a,
               const PlanarMap           &at,
               const Interpolation        interpolation,
               const unsigned int         samples,
               const unsigned int         seed)
  {
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    std::vector<SimilarityIndices>         null;
    PlanarMap                              moved(at.size());
    for (unsigned int k = 0; k < samples; ++k)
    {
      const Complex turn = std::polar(1., angle(random));
      for (std::size_t v = 0; v < at.size(); ++v)
        moved[v] = turn * (k % 2 ? std::conj(at[v]) : at[v]);
      null.push_back(similarity_indices(
        field_a,
        interpolate_field(locator, faces, field_b, moved, interpolation)));
    }
    return null;
  }



  Significance
  significance(const double value, const std::vector<double> &null)
  {
    Significance s;
    const double n = null.size();
    for (const double x : null)
      s.mean += x / n;
    double above = 0;
    for (const double x : null)
    {
      s.sd += (x - s.mean) * (x - s.mean) / std::max(n - 1, 1.);
      above += x >= value ? 1 : 0;
    }
    s.sd      = std::sqrt(s.sd);
    s.z       = s.sd > 0 ? (value - s.mean) / s.sd : 0;
    s.excess  = s.mean < 1 ? (value - s.mean) / (1 - s.mean) : 0;
    s.p_value = (1 + above) / (1 + n);
    return s;
  }



  double
  distribution_distance(std::vector<double> a, std::vector<double> b)
  {
    if (a.empty() || b.empty())
      return 0;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    // March through both sorted lists; between consecutive values the
    // empirical distribution functions are constant.
    double       distance = 0, x = std::min(a[0], b[0]);
    std::size_t  i = 0, j = 0;
    const double na = a.size(), nb = b.size();
    while (i < a.size() || j < b.size())
    {
      const double next
        = j == b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
      distance += std::abs(i / na - j / nb) * (next - x);
      x = next;
      while (i < a.size() && a[i] == x)
        ++i;
      while (j < b.size() && b[j] == x)
        ++j;
    }
    return distance;
  }
} // namespace sulcus
