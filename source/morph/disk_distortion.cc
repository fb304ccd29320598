// How far a map to the disk is from conformal and area preserving, and the
// disk automorphism that best preserves area.

#include <sulcus/base/nelder_mead.h>
#include <sulcus/morph/disk_map.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sulcus
{
  namespace
  {
    double
    mean_abs(const std::vector<double> &values)
    {
      double sum = 0;
      for (const double v : values)
        sum += std::abs(v);
      return values.empty() ? 0 : sum / values.size();
    }

    /**
     * log(share of @p plane / share of @p surface) per entry, the shares
     * taken of each vector's own total; -1e3 where the plane area is 0.
     */
    std::vector<double>
    log_share_ratios(const std::vector<double> &plane,
                     const std::vector<double> &surface)
    {
      const double plane_total
        = std::accumulate(plane.begin(), plane.end(), 0.),
        surface_total = std::accumulate(surface.begin(), surface.end(), 0.);
      std::vector<double> r(plane.size());
      for (std::size_t k = 0; k < plane.size(); ++k)
      {
        const double ratio
          = (plane[k] / plane_total) / (surface[k] / surface_total);
        r[k] = ratio > 0 ? std::log(ratio) : -1e3;
      }
      return r;
    }
  } // namespace



  std::vector<double>
  log_area_ratios(const TriangleMesh &mesh, const PlanarMap &z)
  {
    const auto         &faces = mesh.triangles();
    std::vector<double> plane(faces.size()), surface(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const auto &t = faces[f];
      plane[f]      = std::abs(signed_area2(z[t[0]], z[t[1]], z[t[2]]));
      surface[f]    = mesh.face_area_normal(f).norm();
    }
    return log_share_ratios(plane, surface);
  }



  double
  area_distortion(const TriangleMesh &mesh, const PlanarMap &z)
  {
    return mean_abs(log_area_ratios(mesh, z));
  }



  std::vector<unsigned int>
  flipped_faces(const Triangles &faces, const PlanarMap &z)
  {
    std::vector<unsigned int> flipped;
    for (unsigned int f = 0; f < faces.size(); ++f)
      if (!(signed_area2(z[faces[f][0]], z[faces[f][1]], z[faces[f][2]]) > 0))
        flipped.push_back(f);
    return flipped;
  }



  std::vector<unsigned int>
  squeezed_faces(const TriangleMesh &mesh,
                 const PlanarMap    &z,
                 const double        relative)
  {
    const auto         &faces = mesh.triangles();
    std::vector<double> area(faces.size());
    double              total = 0;
    for (unsigned int f = 0; f < faces.size(); ++f)
      total += std::abs(
        area[f] = signed_area2(z[faces[f][0]], z[faces[f][1]], z[faces[f][2]]));
    const double limit
      = relative * total / std::max<std::size_t>(1, faces.size());

    std::vector<char>         taken(faces.size(), 0);
    std::vector<unsigned int> squeezed, front;
    // Seeds are the flips of (nearly) zero area: a flip of a face of full
    // size is a fold of the map, which cutting would only hide.
    const auto tiny
      = [&](const unsigned int f) { return !(std::abs(area[f]) > limit); };
    for (unsigned int f = 0; f < faces.size(); ++f)
      if (!(area[f] > 0) && tiny(f))
        taken[f] = 1, front.push_back(f);
    while (!front.empty())
    {
      const unsigned int f = front.back();
      front.pop_back();
      squeezed.push_back(f);
      for (const unsigned int v : faces[f])
        for (auto [g, end] = mesh.vertex_faces(v); g != end; ++g)
          if (!taken[*g] && tiny(*g))
            taken[*g] = 1, front.push_back(*g);
    }
    std::sort(squeezed.begin(), squeezed.end());
    return squeezed;
  }



  DiskDistortion
  measure_distortion(const TriangleMesh &mesh, const PlanarMap &z)
  {
    DiskDistortion d;
    const auto    &faces = mesh.triangles();
    d.flips              = flipped_faces(faces, z).size();
    d.log_area_ratio     = log_area_ratios(mesh, z);
    d.area_distortion    = mean_abs(d.log_area_ratio);
    for (const auto &m : beltrami_coefficients(faces, z, mesh.vertices()))
    {
      d.abs_mu.push_back(std::abs(m));
      d.max_abs_mu = std::max(d.max_abs_mu, d.abs_mu.back());
    }
    d.mean_abs_mu = mean_abs(d.abs_mu);
    for (const auto &t : faces)
      for (unsigned int c = 0; c < 3; ++c)
      {
        const unsigned int a = t[c], b = t[(c + 1) % 3], e = t[(c + 2) % 3];
        const auto         u = mesh.vertex(b) - mesh.vertex(a),
                   v         = mesh.vertex(e) - mesh.vertex(a);
        const double on_surface
          = std::atan2(cross_product_3d(u, v).norm(), u * v);
        const double in_disk
          = std::abs(std::arg((z[e] - z[a]) / (z[b] - z[a])));
        d.angle_error_deg.push_back(std::abs(in_disk - on_surface) * 180
                                    / M_PI);
      }
    for (const double a : d.angle_error_deg)
    {
      d.mean_abs_angle_deg += a;
      d.max_abs_angle_deg = std::max(d.max_abs_angle_deg, a);
    }
    d.mean_abs_angle_deg /= d.angle_error_deg.size();
    return d;
  }



  Complex
  optimal_area_mobius(const TriangleMesh &mesh, const PlanarMap &z)
  {
    const auto &faces = mesh.triangles();
    // Surface areas are fixed; only the disk areas move with a.
    const auto surface_of = [&](const std::vector<std::size_t> &subset)
    {
      std::vector<double> areas;
      for (const std::size_t f : subset)
        areas.push_back(mesh.face_area_normal(f).norm());
      return areas;
    };
    const auto objective = [&](const std::vector<std::size_t> &subset,
                               const std::vector<double>      &surface,
                               const Complex                   a)
    {
      std::vector<double> plane(subset.size());
      for (std::size_t k = 0; k < subset.size(); ++k)
      {
        const auto &t = faces[subset[k]];
        plane[k]      = std::abs(signed_area2(disk_automorphism(z[t[0]], a),
                                         disk_automorphism(z[t[1]], a),
                                         disk_automorphism(z[t[2]], a)));
      }
      return mean_abs(log_share_ratios(plane, surface));
    };
    const auto centre = [](const std::array<double, 2> &w)
    { return Complex(w[0], w[1]) / std::sqrt(1 + w[0] * w[0] + w[1] * w[1]); };

    std::vector<std::size_t> all(faces.size()), sample;
    std::iota(all.begin(), all.end(), 0);
    const std::size_t stride = std::max<std::size_t>(1, faces.size() / 5000);
    for (std::size_t f = 0; f < faces.size(); f += stride)
      sample.push_back(f);
    const std::vector<double> sample_surface = surface_of(sample),
                              all_surface    = surface_of(all);

    std::array<double, 2> best{{0, 0}};
    double                best_value = objective(sample, sample_surface, 0.);
    for (int start = -1; start < 6; ++start)
    {
      // w = 0.577 (1, 0) etc. put the first a at radius 0.5.
      const std::array<double, 2> w0
        = start < 0
            ? std::array<double, 2>{{0, 0}}
            : std::array<double, 2>{{0.577 * std::cos(start * M_PI / 3),
                                     0.577 * std::sin(start * M_PI / 3)}};
      double     value = 0;
      const auto w     = nelder_mead<2>(
        [&](const std::array<double, 2> &x)
        { return objective(sample, sample_surface, centre(x)); },
        w0,
        0.2,
        200,
        1e-7,
        value);
      if (value < best_value)
        best_value = value, best = w;
    }
    if (sample.size() < all.size())
    {
      double value = 0;
      best         = nelder_mead<2>([&](const std::array<double, 2> &x)
                            { return objective(all, all_surface, centre(x)); },
                            best,
                            0.02,
                            40,
                            1e-7,
                            value);
    }
    return objective(all, all_surface, centre(best))
               < objective(all, all_surface, 0.)
             ? centre(best)
             : Complex(0);
  }
} // namespace sulcus
