#include <sulcus/base/input_error.h>
#include <sulcus/base/nelder_mead.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/disk_topology.h>
#include <sulcus/morph/landmark_map.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace sulcus
{
  namespace
  {
    /** Cumulative surface length along a curve, as fractions of the total. */
    std::vector<double>
    length_fractions(const TriangleMesh              &mesh,
                     const std::vector<unsigned int> &c)
    {
      std::vector<double> s(c.size(), 0.);
      for (std::size_t k = 1; k < c.size(); ++k)
        s[k] = s[k - 1] + mesh.vertex(c[k]).distance(mesh.vertex(c[k - 1]));
      if (s.back() > 0)
        for (auto &x : s)
          x /= s.back();
      return s;
    }

    /** The point at fraction @p t along the polyline @p z[curve]. */
    Complex
    point_at_fraction(const std::vector<unsigned int> &curve,
                      const std::vector<double>       &fractions,
                      const PlanarMap                 &z,
                      const double                     t)
    {
      if (curve.size() == 1)
        return z[curve[0]];
      const std::size_t j = std::min<std::size_t>(
        std::upper_bound(fractions.begin(), fractions.end(), t)
          - fractions.begin(),
        curve.size() - 1);
      const std::size_t i     = j == 0 ? 0 : j - 1;
      const double      width = fractions[i + 1] - fractions[i];
      const double      u     = width > 0 ? (t - fractions[i]) / width : 0;
      return z[curve[i]]
             + std::clamp(u, 0., 1.) * (z[curve[i + 1]] - z[curve[i]]);
    }

    double
    mean_distance(const PlanarMap                   &z,
                  const std::vector<LandmarkTarget> &targets)
    {
      double sum = 0;
      for (const auto &t : targets)
        sum += std::abs(z[t.vertex] - t.target);
      return targets.empty() ? 0 : sum / targets.size();
    }

    /** Averages a face field to the vertices and back, @p passes times. */
    void
    smooth(const TriangleMesh   &mesh,
           std::vector<Complex> &mu,
           unsigned int          passes)
    {
      std::vector<Complex> at_vertex(mesh.n_vertices());
      for (unsigned int pass = 0; pass < passes; ++pass)
      {
        for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        {
          const auto [first, last] = mesh.vertex_faces(v);
          Complex sum              = 0;
          for (auto f = first; f != last; ++f)
            sum += mu[*f];
          at_vertex[v] = sum / double(last - first);
        }
        for (unsigned int f = 0; f < mesh.n_faces(); ++f)
          mu[f] = (at_vertex[mesh.face(f)[0]] + at_vertex[mesh.face(f)[1]]
                   + at_vertex[mesh.face(f)[2]])
                  / 3.;
      }
    }
    /**
     * Solves the dense system @p a x = @p b (n x n, row-major, real) for a
     * complex right-hand side by Gaussian elimination with partial
     * pivoting, overwriting both; @p b receives x. The thin-plate system is
     * symmetric but indefinite (its affine block is zero) and a few hundred
     * rows at most, so this is all it needs.
     */
    void
    solve_dense(std::vector<double> &a, std::vector<Complex> &b)
    {
      const std::size_t n = b.size();
      for (std::size_t k = 0; k < n; ++k)
      {
        std::size_t pivot = k;
        for (std::size_t i = k + 1; i < n; ++i)
          if (std::abs(a[i * n + k]) > std::abs(a[pivot * n + k]))
            pivot = i;
        if (a[pivot * n + k] == 0)
          throw std::runtime_error("singular thin-plate spline system");
        if (pivot != k)
        {
          for (std::size_t j = 0; j < n; ++j)
            std::swap(a[k * n + j], a[pivot * n + j]);
          std::swap(b[k], b[pivot]);
        }
        for (std::size_t i = k + 1; i < n; ++i)
        {
          const double factor = a[i * n + k] / a[k * n + k];
          if (factor == 0)
            continue;
          for (std::size_t j = k + 1; j < n; ++j)
            a[i * n + j] -= factor * a[k * n + j];
          b[i] -= factor * b[k];
        }
      }
      for (std::size_t i = n; i-- > 0;)
      {
        Complex sum = b[i];
        for (std::size_t j = i + 1; j < n; ++j)
          sum -= a[i * n + j] * b[j];
        b[i] = sum / a[i * n + i];
      }
    }

    /**
     * A smooth first guess of the landmark map: the thin-plate spline
     * displacement (kernel r^2 log r plus an affine part) that moves the
     * landmarks onto their targets and leaves up to 256 boundary vertices
     * where they are, with the boundary then put back onto the circle.
     * Pinning points in a harmonic map instead gives logarithmic spikes
     * around each pin, which fold the triangles there.
     */
    PlanarMap
    thin_plate_warp(const PlanarMap                   &domain,
                    const std::vector<unsigned int>   &loop,
                    const std::vector<LandmarkTarget> &targets)
    {
      std::vector<Complex> at, shift;
      for (const auto &t : targets)
        at.push_back(domain[t.vertex]),
          shift.push_back(t.target - domain[t.vertex]);
      const std::size_t stride = std::max<std::size_t>(1, loop.size() / 256);
      for (std::size_t k = 0; k < loop.size(); k += stride)
        at.push_back(domain[loop[k]]), shift.push_back(0.);
      const unsigned int m      = at.size();
      const auto         kernel = [](const Complex &a, const Complex &b)
      {
        const double r2 = std::norm(a - b);
        return r2 > 0 ? 0.5 * r2 * std::log(r2) : 0.;
      };
      const unsigned int  n = m + 3;
      std::vector<double> system(n * n, 0.);
      for (unsigned int i = 0; i < m; ++i)
      {
        for (unsigned int j = 0; j < m; ++j)
          system[i * n + j] = kernel(at[i], at[j]);
        const double affine[3] = {1, at[i].real(), at[i].imag()};
        for (unsigned int d = 0; d < 3; ++d)
          system[i * n + m + d] = system[(m + d) * n + i] = affine[d];
      }
      std::vector<Complex> w(n, 0.);
      for (unsigned int i = 0; i < m; ++i)
        w[i] = shift[i];
      solve_dense(system, w);
      PlanarMap warped(domain.size());
      for (std::size_t v = 0; v < domain.size(); ++v)
      {
        const Complex &z = domain[v];
        Complex        d = w[m] + w[m + 1] * z.real() + w[m + 2] * z.imag();
        for (unsigned int i = 0; i < m; ++i)
          d += w[i] * kernel(z, at[i]);
        warped[v] = z + d;
      }
      for (const unsigned int v : loop)
        warped[v] = domain[v];
      return warped;
    }
  } // namespace



  LandmarkCurves
  read_landmark_file(const std::string &file,
                     const unsigned int n_vertices,
                     const unsigned int base)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file, 0, "cannot open this landmark file");
    LandmarkCurves curves;
    std::string    line;
    for (unsigned int number = 1; std::getline(in, line); ++number)
    {
      line = line.substr(0, line.find('#'));
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream        words(line);
      std::vector<unsigned int> curve;
      std::string               word;
      while (words >> word)
      {
        char      *end   = nullptr;
        const long index = std::strtol(word.c_str(), &end, 10);
        if (*end != '\0')
          throw InputError(file,
                           number,
                           "'" + word + "' is not a vertex number");
        if (index < long(base) || index >= long(n_vertices + base))
          throw InputError(file,
                           number,
                           "vertex " + word
                             + " does not exist (the surface has "
                             + std::to_string(n_vertices)
                             + " vertices, numbered from "
                             + std::to_string(base)
                             + (base == 0 ? "; --landmark-base 1 reads files "
                                            "numbered from 1"
                                          : "")
                             + ")");
        curve.push_back(index - base);
      }
      if (!curve.empty())
        curves.push_back(curve);
    }
    if (curves.empty())
      throw InputError(file, 0, "the landmark file has no curves");
    return curves;
  }



  LandmarkCurves
  locate_landmarks(const LandmarkCurves                &file_curves,
                   const std::vector<dealii::Point<3>> &points,
                   const TriangleMesh                  &mesh,
                   double                              &max_shift)
  {
    max_shift = 0;
    LandmarkCurves curves;
    for (const auto &file_curve : file_curves)
    {
      std::vector<unsigned int> curve;
      for (const unsigned int i : file_curve)
      {
        unsigned int best      = 0;
        double       best_dist = 1e300;
        for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        {
          const double d = mesh.vertex(v).distance_square(points[i]);
          if (d < best_dist)
            best_dist = d, best = v;
        }
        max_shift = std::max(max_shift, std::sqrt(best_dist));
        if (!mesh.on_boundary(best) && (curve.empty() || curve.back() != best))
          curve.push_back(best);
      }
      curves.push_back(curve);
    }
    return curves;
  }



  std::vector<LandmarkTarget>
  landmark_targets(const TriangleMesh          &a,
                   const LandmarkCurves        &curves_a,
                   const TriangleMesh          &b,
                   const LandmarkCurves        &curves_b,
                   const PlanarMap             &zb,
                   const std::string           &source,
                   const double                 pin_spacing,
                   std::vector<LandmarkTarget> &between)
  {
    between.clear();
    if (curves_a.size() != curves_b.size())
      throw InputError(source,
                       0,
                       "the landmark files have "
                         + std::to_string(curves_a.size()) + " and "
                         + std::to_string(curves_b.size())
                         + " curves; curve k of one is matched with curve k "
                           "of the other, so the counts must agree");
    std::vector<LandmarkTarget> targets;
    std::set<unsigned int>      used;
    for (std::size_t k = 0; k < curves_a.size(); ++k)
    {
      if (curves_a[k].empty() || curves_b[k].empty())
        throw InputError(source,
                         0,
                         "landmark curve " + std::to_string(k + 1)
                           + " lies on the boundary of the disk only");
      const auto sa = length_fractions(a, curves_a[k]);
      const auto sb = length_fractions(b, curves_b[k]);
      // Pin the curve every few edges, not at every vertex: two jagged
      // vertex paths pinned onto each other vertex by vertex force folds.
      double length = 0;
      for (std::size_t i = 1; i < curves_a[k].size(); ++i)
        length
          += a.vertex(curves_a[k][i]).distance(a.vertex(curves_a[k][i - 1]));
      const double spacing = length > 0 ? pin_spacing / length : 1;
      double       last    = -1;
      for (std::size_t i = 0; i < curves_a[k].size(); ++i)
      {
        const LandmarkTarget t{curves_a[k][i],
                               point_at_fraction(curves_b[k], sb, zb, sa[i])};
        if ((i == 0 || i + 1 == curves_a[k].size() || sa[i] - last >= spacing)
            && used.insert(curves_a[k][i]).second)
        {
          targets.push_back(t);
          last = sa[i];
        }
        else
          between.push_back(t);
      }
    }
    // The vertices between the pins: each once, and none that a curve pins.
    std::set<unsigned int> listed;
    between.erase(std::remove_if(between.begin(),
                                 between.end(),
                                 [&](const LandmarkTarget &t) {
                                   return used.count(t.vertex) > 0
                                          || !listed.insert(t.vertex).second;
                                 }),
                  between.end());
    return targets;
  }



  DiskAutomorphism
  fit_disk_automorphism(const PlanarMap                   &z,
                        const std::vector<LandmarkTarget> &targets)
  {
    const auto transform = [](const std::array<double, 3> &p)
    {
      DiskAutomorphism m;
      m.centre = Complex(p[1], p[2]) / std::sqrt(1 + p[1] * p[1] + p[2] * p[2]);
      m.rotation = p[0];
      return m;
    };
    const auto misfit = [&](const std::array<double, 3> &p)
    {
      const DiskAutomorphism m   = transform(p);
      double                 sum = 0;
      for (const auto &t : targets)
        sum += std::norm(m(z[t.vertex]) - t.target);
      return sum;
    };
    std::array<double, 3> best{{0, 0, 0}};
    double                best_value = misfit(best);
    for (unsigned int k = 0; k < 8; ++k)
    {
      double     value = 0;
      const auto p     = nelder_mead<3>(
        misfit, {{k * M_PI / 4, 0, 0}}, 0.3, 600, 1e-12, value);
      if (value < best_value)
        best_value = value, best = p;
    }
    return transform(best);
  }



  Registration
  register_landmarks(const TriangleMesh                &mesh,
                     const PlanarMap                   &z,
                     const std::vector<LandmarkTarget> &targets,
                     const std::vector<LandmarkTarget> &between,
                     const RegistrationOptions         &options,
                     PlanarMap                         &aligned_domain)
  {
    const auto   start = Clock::now();
    Registration r;
    r.landmark_error_initial = mean_distance(z, targets);

    // Rough alignment by a disk automorphism fitted to the landmarks.
    r.alignment       = fit_disk_automorphism(z, targets);
    PlanarMap &domain = aligned_domain;
    domain.resize(z.size());
    for (std::size_t v = 0; v < z.size(); ++v)
      domain[v] = r.alignment(z[v]);
    r.landmark_error_aligned = mean_distance(domain, targets);

    // Quasi-conformal iterations with the landmarks and the boundary fixed.
    const auto                         loop  = ordered_boundary_loops(mesh)[0];
    std::vector<unsigned int>          fixed = loop;
    std::vector<std::array<double, 2>> values;
    for (const unsigned int v : fixed)
      values.push_back({{domain[v].real(), domain[v].imag()}});
    for (const auto &t : targets)
    {
      fixed.push_back(t.vertex);
      values.push_back({{t.target.real(), t.target.imag()}});
    }
    FixedPatternSolver   solver(mesh.triangles(), mesh.n_vertices(), fixed);
    std::vector<Complex> mu
      = beltrami_coefficients(mesh.triangles(),
                              domain,
                              thin_plate_warp(domain, loop, targets));
    smooth(mesh, mu, options.smoothing_passes);
    for (auto &m : mu)
      if (std::abs(m) > options.mu_cap)
        m *= options.mu_cap / std::abs(m);
    const auto solve = [&]()
    {
      solver.factorise(
        beltrami_face_matrices(mesh.triangles(), domain, mu, options.mu_cap));
      const auto xy = solver.solve(values);
      PlanarMap  f(xy.size());
      for (std::size_t v = 0; v < xy.size(); ++v)
        f[v] = Complex(xy[v][0], xy[v][1]);
      return f;
    };
    r.z                    = solve();
    const auto count_flips = [&](const PlanarMap &f)
    { return flipped_faces(mesh.triangles(), f).size(); };
    for (r.iterations = 1; r.iterations <= options.max_iterations;
         ++r.iterations)
    {
      auto next = beltrami_coefficients(mesh.triangles(), domain, r.z);
      smooth(mesh, next, options.smoothing_passes);
      double change = 0;
      for (std::size_t f = 0; f < next.size(); ++f)
      {
        if (std::abs(next[f]) > options.mu_cap)
          next[f] *= options.mu_cap / std::abs(next[f]);
        change += std::abs(next[f] - mu[f]);
      }
      mu  = next;
      r.z = solve();
      // Flipped triangles unfold slowly (over some hundred iterations on
      // a real brain), so settling mu alone is not enough to stop.
      if (change / mu.size() < options.tolerance && count_flips(r.z) == 0)
        break;
    }
    r.iterations = std::min(r.iterations, options.max_iterations);
    if (count_flips(r.z) > 0)
    {
      // Last resort: untangle with the landmarks kept, if that helps.
      std::vector<unsigned int> landmarks;
      for (const auto &t : targets)
        landmarks.push_back(t.vertex);
      PlanarMap  untangled      = r.z;
      double     solver_seconds = 0;
      const auto moved
        = untangle(mesh, untangled, landmarks, solver_seconds, true);
      if (count_flips(untangled) < count_flips(r.z))
        r.z = untangled, r.untangled_vertices = moved;
    }
    r.landmark_error = between.empty()
                         ? std::numeric_limits<double>::quiet_NaN()
                         : mean_distance(r.z, between);
    r.flips          = count_flips(r.z);
    for (const auto &m : beltrami_coefficients(mesh.triangles(), domain, r.z))
    {
      r.mean_abs_mu += std::abs(m) / mesh.n_faces();
      r.max_abs_mu = std::max(r.max_abs_mu, std::abs(m));
    }
    r.seconds = seconds_since(start);
    return r;
  }
} // namespace sulcus
