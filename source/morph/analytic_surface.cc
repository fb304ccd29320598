#include <sulcus/base/input_error.h>
#include <sulcus/morph/analytic_surface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <unordered_map>

namespace sulcus
{
  namespace
  {
    constexpr double ellipsoid_axes[3] = {1.0, 0.8, 0.6};
    constexpr double torus_major       = 1.0;
    constexpr double torus_minor       = 0.4;

    /** The subdivided icosahedron on the unit sphere. */
    SurfaceMesh
    icosphere(const unsigned int level)
    {
      const double       t = (1 + std::sqrt(5.)) / 2;
      SurfaceMesh        m;
      const double       corners[12][3] = {{-1, t, 0},
                                           {1, t, 0},
                                           {-1, -t, 0},
                                           {1, -t, 0},
                                           {0, -1, t},
                                           {0, 1, t},
                                           {0, -1, -t},
                                           {0, 1, -t},
                                           {t, 0, -1},
                                           {t, 0, 1},
                                           {-t, 0, -1},
                                           {-t, 0, 1}};
      const unsigned int faces[20][3]
        = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
      for (const auto &c : corners)
      {
        const dealii::Point<3> q(c[0], c[1], c[2]);
        m.vertices.push_back(q / q.norm());
      }
      for (const auto &f : faces)
        m.triangles.push_back({{f[0], f[1], f[2]}});
      for (unsigned int l = 0; l < level; ++l)
      {
        std::map<std::pair<unsigned int, unsigned int>, unsigned int> middle;
        const auto mid = [&](unsigned int a, unsigned int b)
        {
          const auto key = std::minmax(a, b);
          const auto it  = middle.find(key);
          if (it != middle.end())
            return it->second;
          const dealii::Point<3> q = 0.5 * (m.vertices[a] + m.vertices[b]);
          m.vertices.push_back(q / q.norm());
          return middle[key] = m.vertices.size() - 1;
        };
        std::vector<std::array<unsigned int, 3>> finer;
        finer.reserve(4 * m.triangles.size());
        for (const auto &f : m.triangles)
        {
          const unsigned int a = mid(f[0], f[1]), b = mid(f[1], f[2]),
                             c = mid(f[2], f[0]);
          finer.push_back({{f[0], a, c}});
          finer.push_back({{f[1], b, a}});
          finer.push_back({{f[2], c, b}});
          finer.push_back({{a, b, c}});
        }
        m.triangles.swap(finer);
      }
      return m;
    }

    /**
     * A grid of nu x nv points from @p point(i, j), periodic in i, and in j
     * when @p periodic_v, split into triangles along one diagonal.
     */
    template <typename Map>
    SurfaceMesh
    parameter_grid(const unsigned int nu,
                   const unsigned int nv,
                   const bool         periodic_v,
                   const Map         &point)
    {
      SurfaceMesh        m;
      const unsigned int rows = periodic_v ? nv : nv + 1;
      for (unsigned int i = 0; i < nu; ++i)
        for (unsigned int j = 0; j < rows; ++j)
          m.vertices.push_back(point(i, j));
      const auto id = [&](unsigned int i, unsigned int j)
      { return (i % nu) * rows + (j % rows); };
      for (unsigned int i = 0; i < nu; ++i)
        for (unsigned int j = 0; j < nv; ++j)
        {
          m.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
          m.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
        }
      return m;
    }
  } // namespace



  TestMeshKind
  parse_test_mesh_kind(const std::string &name)
  {
    if (name == "regular")
      return TestMeshKind::regular;
    if (name == "jittered")
      return TestMeshKind::jittered;
    if (name == "marching")
      return TestMeshKind::marching;
    throw InputError("<command line>",
                     0,
                     "unknown mesh kind '" + name
                       + "' (known: regular, jittered, marching)");
  }



  AnalyticSurface::AnalyticSurface(const std::string &name)
      : shape(name)
  {
    if (name != "sphere" && name != "ellipsoid" && name != "torus"
        && name != "cylinder")
      throw InputError("<command line>",
                       0,
                       "unknown analytic surface '" + name
                         + "' (known: sphere, ellipsoid, torus, cylinder)");
  }



  double
  AnalyticSurface::value(const dealii::Point<3> &p) const
  {
    if (shape == "sphere")
      return p.square() - 1;
    if (shape == "ellipsoid")
    {
      double s = -1;
      for (unsigned int d = 0; d < 3; ++d)
        s += std::pow(p[d] / ellipsoid_axes[d], 2);
      return s;
    }
    if (shape == "torus")
    {
      const double rho = std::hypot(p[0], p[1]);
      return std::pow(rho - torus_major, 2) + p[2] * p[2]
             - torus_minor * torus_minor;
    }
    return p[0] * p[0] + p[1] * p[1] - 1;
  }



  dealii::Tensor<1, 3>
  AnalyticSurface::gradient(const dealii::Point<3> &p) const
  {
    dealii::Tensor<1, 3> g;
    if (shape == "sphere")
      return 2 * p;
    if (shape == "ellipsoid")
    {
      for (unsigned int d = 0; d < 3; ++d)
        g[d] = 2 * p[d] / std::pow(ellipsoid_axes[d], 2);
      return g;
    }
    if (shape == "torus")
    {
      const double rho    = std::hypot(p[0], p[1]);
      const double factor = 2 * (1 - torus_major / rho);
      return dealii::Tensor<1, 3>({factor * p[0], factor * p[1], 2 * p[2]});
    }
    return dealii::Tensor<1, 3>({2 * p[0], 2 * p[1], 0});
  }



  dealii::Tensor<2, 3>
  AnalyticSurface::hessian(const dealii::Point<3> &p) const
  {
    dealii::Tensor<2, 3> a;
    if (shape == "sphere")
      for (unsigned int d = 0; d < 3; ++d)
        a[d][d] = 2;
    else if (shape == "ellipsoid")
      for (unsigned int d = 0; d < 3; ++d)
        a[d][d] = 2 / std::pow(ellipsoid_axes[d], 2);
    else if (shape == "torus")
    {
      const double rho  = std::hypot(p[0], p[1]);
      const double rho3 = rho * rho * rho;
      a[0][0]           = 2 - 2 * torus_major * p[1] * p[1] / rho3;
      a[1][1]           = 2 - 2 * torus_major * p[0] * p[0] / rho3;
      a[0][1] = a[1][0] = 2 * torus_major * p[0] * p[1] / rho3;
      a[2][2]           = 2;
    }
    else
      a[0][0] = a[1][1] = 2;
    return a;
  }



  dealii::Point<3>
  AnalyticSurface::project(const dealii::Point<3> &p) const
  {
    dealii::Point<3> q = p;
    for (unsigned int it = 0; it < 20; ++it)
    {
      const auto   g = gradient(q);
      const double f = value(q);
      q -= f / g.norm_square() * g;
      if (std::abs(f) < 1e-15)
        break;
    }
    return q;
  }



  std::pair<double, double>
  AnalyticSurface::curvature(const dealii::Point<3> &p) const
  {
    const auto   g  = gradient(p);
    const auto   a  = hessian(p);
    const double g2 = g.norm_square(), gn = std::sqrt(g2);
    const double H = (g2 * dealii::trace(a) - g * (a * g)) / (2 * g2 * gn);
    // adj(A) = det(A) A^-1 for invertible A; written out to allow singular A.
    dealii::Tensor<2, 3> adj;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
      {
        const unsigned int i1 = (j + 1) % 3, i2 = (j + 2) % 3;
        const unsigned int j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        adj[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
      }
    return {H, g * (adj * g) / (g2 * g2)};
  }



  SurfaceMesh
  AnalyticSurface::regular_mesh(const unsigned int level) const
  {
    const unsigned int scale = 1u << level;
    if (shape == "sphere" || shape == "ellipsoid")
    {
      SurfaceMesh m = icosphere(level + 1);
      if (shape == "ellipsoid")
        for (auto &v : m.vertices)
          for (unsigned int d = 0; d < 3; ++d)
            v[d] *= ellipsoid_axes[d];
      return m;
    }
    if (shape == "torus")
      return parameter_grid(16 * scale,
                            8 * scale,
                            true,
                            [&](unsigned int i, unsigned int j)
                            {
                              const double u = 2 * M_PI * i / (16. * scale);
                              const double v = 2 * M_PI * j / (8. * scale);
                              const double r
                                = torus_major + torus_minor * std::cos(v);
                              return dealii::Point<3>(r * std::cos(u),
                                                      r * std::sin(u),
                                                      torus_minor
                                                        * std::sin(v));
                            });
    return parameter_grid(16 * scale,
                          5 * scale,
                          false,
                          [&](unsigned int i, unsigned int j)
                          {
                            const double u = 2 * M_PI * i / (16. * scale);
                            return dealii::Point<3>(std::cos(u),
                                                    std::sin(u),
                                                    -1 + 2. * j / (5. * scale));
                          });
  }



  SurfaceMesh
  AnalyticSurface::marching_mesh(const unsigned int level) const
  {
    // Grid over the bounding box, shifted by an irrational fraction of a
    // cell so that no grid point lies on the surface.
    const double     h = 0.2 / (1u << level);
    dealii::Point<3> lo, hi;
    if (shape == "torus")
    {
      lo = dealii::Point<3>(-1.5, -1.5, -0.5);
      hi = dealii::Point<3>(1.5, 1.5, 0.5);
    }
    else if (shape == "cylinder")
    {
      lo = dealii::Point<3>(-1.1, -1.1, -1);
      hi = dealii::Point<3>(1.1, 1.1, 1);
    }
    else
    {
      lo = dealii::Point<3>(-1.1, -1.1, -1.1);
      hi = dealii::Point<3>(1.1, 1.1, 1.1);
    }
    std::array<unsigned int, 3> n;
    for (unsigned int d = 0; d < 3; ++d)
    {
      lo[d] -= 0.682 * h;
      n[d] = std::ceil((hi[d] - lo[d]) / h) + 1;
    }
    if (shape == "cylinder") // the tube ends on the grid's first and last
    {                        // planes, z = -1 and z = 1
      lo[2] = -1;
      n[2]  = std::lround(2 / h) + 1;
    }
    const auto index = [&](unsigned int i, unsigned int j, unsigned int k)
    { return (std::size_t(k) * n[1] + j) * n[0] + i; };
    const auto grid_point = [&](std::size_t id)
    {
      const unsigned int i = id % n[0], j = (id / n[0]) % n[1],
                         k = id / (std::size_t(n[0]) * n[1]);
      return dealii::Point<3>(lo[0] + i * h, lo[1] + j * h, lo[2] + k * h);
    };
    const std::size_t   n_points = std::size_t(n[0]) * n[1] * n[2];
    std::vector<double> f(n_points);
    for (std::size_t id = 0; id < f.size(); ++id)
      f[id] = value(grid_point(id));

    SurfaceMesh                               m;
    std::unordered_map<std::size_t, unsigned> edge_vertex;
    const auto crossing = [&](std::size_t a, std::size_t b)
    {
      const std::size_t key = std::min(a, b) * f.size() + std::max(a, b);
      const auto        it  = edge_vertex.find(key);
      if (it != edge_vertex.end())
        return it->second;
      // Bisection along the edge: F is smooth there, and the end values
      // have opposite signs.
      dealii::Point<3> pa = grid_point(a), pb = grid_point(b);
      double           fa = f[a];
      for (unsigned int it = 0; it < 60; ++it)
      {
        const dealii::Point<3> pm = 0.5 * (pa + pb);
        const double           fm = value(pm);
        if ((fm < 0) == (fa < 0))
        {
          pa = pm;
          fa = fm;
        }
        else
          pb = pm;
      }
      m.vertices.push_back(0.5 * (pa + pb));
      return edge_vertex[key] = m.vertices.size() - 1;
    };

    // Kuhn's six tetrahedra of a cube share its main diagonal.
    static const unsigned int perms[6][3]
      = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (unsigned int k = 0; k + 1 < n[2]; ++k)
      for (unsigned int j = 0; j + 1 < n[1]; ++j)
        for (unsigned int i = 0; i + 1 < n[0]; ++i)
          for (const auto &perm : perms)
          {
            std::array<unsigned int, 3> c = {{i, j, k}};
            std::array<std::size_t, 4>  tet;
            tet[0] = index(c[0], c[1], c[2]);
            for (unsigned int s = 0; s < 3; ++s)
            {
              ++c[perm[s]];
              tet[s + 1] = index(c[0], c[1], c[2]);
            }
            std::vector<std::size_t> in, out;
            for (const auto v : tet)
              (f[v] < 0 ? in : out).push_back(v);
            if (in.size() == 1 || in.size() == 3)
            {
              const auto &lone = (in.size() == 1) ? in : out;
              const auto &rest = (in.size() == 1) ? out : in;
              m.triangles.push_back({{crossing(lone[0], rest[0]),
                                      crossing(lone[0], rest[1]),
                                      crossing(lone[0], rest[2])}});
            }
            else if (in.size() == 2)
            {
              const unsigned int p = crossing(in[0], out[0]),
                                 q = crossing(in[0], out[1]),
                                 r = crossing(in[1], out[1]),
                                 s = crossing(in[1], out[0]);
              m.triangles.push_back({{p, q, r}});
              m.triangles.push_back({{p, r, s}});
            }
          }
    return m;
  }



  void
  AnalyticSurface::jitter_vertices(SurfaceMesh       &m,
                                   const double       jitter,
                                   const unsigned int seed) const
  {
    std::vector<double> shortest(m.vertices.size(),
                                 std::numeric_limits<double>::max());
    for (const auto &t : m.triangles)
      for (unsigned int e = 0; e < 3; ++e)
      {
        const unsigned int a = t[e], b = t[(e + 1) % 3];
        const double       l = m.vertices[a].distance(m.vertices[b]);
        shortest[a]          = std::min(shortest[a], l);
        shortest[b]          = std::min(shortest[b], l);
      }
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    for (unsigned int v = 0; v < m.vertices.size(); ++v)
    {
      auto &p = m.vertices[v];
      auto  n = gradient(p);
      n /= n.norm();
      dealii::Tensor<1, 3> d(
        {uniform(random), uniform(random), uniform(random)});
      d -= (d * n) * n;
      if (open() && std::abs(std::abs(p[2]) - 1) < 1e-12)
        d[2] = 0; // the cylinder's rims stay on their planes
      const double z = p[2];
      p += jitter * shortest[v] * d;
      p = project(p);
      if (open() && std::abs(std::abs(z) - 1) < 1e-12)
        p[2] = z;
    }
  }



  SurfaceMesh
  AnalyticSurface::mesh(const TestMeshKind kind,
                        const unsigned int level,
                        const double       jitter,
                        const unsigned int seed) const
  {
    // Beyond these levels the meshes (or the marching grid) outgrow the
    // memory of a workstation.
    const unsigned int max_level = (kind == TestMeshKind::marching) ? 4 : 7;
    if (level > max_level)
      throw InputError("<command line>",
                       0,
                       "level " + std::to_string(level) + " is too fine for a "
                         + (kind == TestMeshKind::marching ? "marching"
                                                           : "regular or "
                                                             "jittered")
                         + " mesh (at most " + std::to_string(max_level) + ")");
    if (kind == TestMeshKind::marching)
      return marching_mesh(level);
    SurfaceMesh m = regular_mesh(level);
    if (kind == TestMeshKind::jittered)
      jitter_vertices(m, jitter, seed);
    return m;
  }
} // namespace sulcus
