#include <sulcus/base/input_error.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/surface_statistics.h>
#include <sulcus/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace sulcus
{
  RescaleClip
  RescaleClip::parse(const std::string &text)
  {
    RescaleClip c;
    if (text == "none")
    {
      c.kind = Kind::none;
      return c;
    }
    const auto        colon = text.find(':');
    const std::string kind  = text.substr(0, colon);
    char             *end   = nullptr;
    const std::string number
      = (colon == std::string::npos) ? "" : text.substr(colon + 1);
    c.value              = std::strtod(number.c_str(), &end);
    const bool number_ok = !number.empty() && *end == '\0'
                           && std::isfinite(c.value) && c.value > 0;
    if (kind == "sigma" && number_ok)
      c.kind = Kind::sigma;
    else if (kind == "percentile" && number_ok && c.value < 50)
      c.kind = Kind::percentile;
    else
      throw InputError("<command line>",
                       0,
                       "bad clipping '" + text
                         + "' (use none, sigma:K with K > 0, or "
                           "percentile:P with 0 < P < 50)");
    return c;
  }



  std::string
  RescaleClip::to_string() const
  {
    std::ostringstream s;
    if (kind == Kind::none)
      return "none";
    s << (kind == Kind::sigma ? "sigma:" : "percentile:") << value;
    return s.str();
  }



  std::vector<double>
  rescaled_mean_curvature(const std::vector<double> &mean,
                          const RescaleClip         &clip)
  {
    double lo = *std::min_element(mean.begin(), mean.end());
    double hi = *std::max_element(mean.begin(), mean.end());
    if (clip.kind == RescaleClip::Kind::sigma)
    {
      const double m
        = std::accumulate(mean.begin(), mean.end(), 0.) / mean.size();
      double var = 0;
      for (const double h : mean)
        var += (h - m) * (h - m);
      const double sigma = std::sqrt(var / mean.size());
      lo                 = std::max(lo, m - clip.value * sigma);
      hi                 = std::min(hi, m + clip.value * sigma);
    }
    else if (clip.kind == RescaleClip::Kind::percentile)
    {
      lo = quantile(mean, clip.value / 100.);
      hi = quantile(mean, 1 - clip.value / 100.);
    }
    std::vector<double> r(mean.size(), 0.);
    if (!(hi > lo))
      return r; // constant H (a sphere): no spread to rescale
    for (std::size_t i = 0; i < mean.size(); ++i)
      r[i] = 2 * (std::clamp(mean[i], lo, hi) - lo) / (hi - lo) - 1;
    return r;
  }



  double
  Histogram::mode() const
  {
    const unsigned int i
      = std::max_element(count.begin(), count.end()) - count.begin();
    return 0.5 * (bin_lo(i) + bin_hi(i));
  }



  std::vector<double>
  Histogram::peaks(const unsigned int n, const unsigned int half_width) const
  {
    const int           m = count.size(), w = half_width;
    std::vector<double> smooth(m, 0.);
    for (int i = 0; i < m; ++i)
      for (int j = std::max(0, i - w); j <= std::min(m - 1, i + w); ++j)
        smooth[i] += count[j];
    std::vector<std::pair<double, int>> maxima;
    for (int i = 0; i < m; ++i)
    {
      bool top = smooth[i] > 0;
      for (int j = std::max(0, i - w); top && j <= std::min(m - 1, i + w); ++j)
        if (smooth[j] > smooth[i] || (smooth[j] == smooth[i] && j < i))
          top = false;
      if (top)
        maxima.emplace_back(-smooth[i], i);
    }
    std::sort(maxima.begin(), maxima.end());
    std::vector<double> centres;
    for (unsigned int k = 0; k < std::min<std::size_t>(n, maxima.size()); ++k)
    {
      // The centre of a plateau of equal smoothed counts, not its left end.
      const int i    = maxima[k].second;
      int       last = i;
      while (last + 1 < m && smooth[last + 1] == smooth[i])
        ++last;
      centres.push_back(lo + (hi - lo) * (0.5 * (i + last) + 0.5) / m);
    }
    return centres;
  }



  Histogram
  make_histogram(const std::vector<double> &values,
                 const std::vector<double> &weights,
                 const double               lo,
                 const double               hi,
                 const unsigned int         bins)
  {
    // A constant field (a sphere's H) has no range: centre one on it.
    const double width = (hi > lo) ? hi - lo : std::max(1., std::abs(lo));
    Histogram    h{(hi > lo) ? lo : lo - 0.5 * width,
                (hi > lo) ? hi : lo + 0.5 * width,
                std::vector<double>(bins, 0.),
                {}};
    double total = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      const double w = weights.empty() ? 1. : weights[i];
      // Clamp as a double: an outlier far outside [lo, hi] must not
      // overflow the conversion to int (NaN goes to the first bin).
      const double x = (values[i] - h.lo) / (h.hi - h.lo) * bins;
      const int    b = !(x >= 0) ? 0 : (x >= bins ? int(bins) - 1 : int(x));
      h.count[b] += w;
      total += w;
    }
    h.probability = h.count;
    for (auto &p : h.probability)
      p = (total > 0) ? p / total : 0.;
    return h;
  }



  ShapeClassFractions
  shape_class_fractions(const std::vector<double> &si,
                        const std::vector<double> &weights,
                        const double               band)
  {
    ShapeClassFractions c;
    double              total = 0;
    for (std::size_t i = 0; i < si.size(); ++i)
    {
      const double w = weights.empty() ? 1. : weights[i];
      total += w;
      const double s = si[i];
      if (s < -0.5)
        c.sulcal_pit += w;
      else if (s < -band)
        c.sulcal_saddle += w;
      else if (s <= band)
        c.saddle += w;
      else if (s <= 0.5)
        c.gyral_saddle += w;
      else
        c.gyral_node += w;
    }
    if (!(total > 0))
      return c; // no area at all: every fraction is 0
    for (double *f : {&c.sulcal_pit,
                      &c.sulcal_saddle,
                      &c.saddle,
                      &c.gyral_saddle,
                      &c.gyral_node})
      *f /= total;
    return c;
  }



  double
  quantile(std::vector<double> values, const double q)
  {
    if (values.empty())
      return 0;
    const std::size_t k
      = std::min(values.size() - 1, std::size_t(q * (values.size() - 1) + 0.5));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
  }



  CurvatureIndices
  curvature_indices(const std::vector<double> &k1,
                    const std::vector<double> &k2,
                    const std::vector<double> &vertex_areas)
  {
    CurvatureIndices c;
    for (std::size_t v = 0; v < vertex_areas.size(); ++v)
    {
      const double a = std::max(std::abs(k1[v]), std::abs(k2[v]));
      const double b = std::min(std::abs(k1[v]), std::abs(k2[v]));
      c.folding_index += a * (a - b) * vertex_areas[v];
      c.intrinsic_curvature_index
        += std::max(k1[v] * k2[v], 0.) * vertex_areas[v];
    }
    c.folding_index /= 4 * M_PI;
    c.intrinsic_curvature_index /= 4 * M_PI;
    return c;
  }



  GlobalMeasures
  global_measures(const TriangleMesh &mesh)
  {
    GlobalMeasures g;
    g.area           = mesh.area();
    g.volume         = mesh.closed() ? mesh.volume() : 0.;
    auto       start = Clock::now();
    const auto hull  = convex_hull_triangles(mesh.vertices());
    g.hull_seconds   = seconds_since(start);
    start            = Clock::now();
    g.hull_area      = area_of_triangles(hull);
    // A degenerate (collinear) surface has no hull area; it is its own hull.
    g.gyrification_index = (g.hull_area > 0) ? g.area / g.hull_area : 1.;
    g.sulcal_depth       = distance_to_hull(hull, mesh.vertices());
    g.depth_seconds      = seconds_since(start);
    g.hull               = hull;
    return g;
  }
} // namespace sulcus
