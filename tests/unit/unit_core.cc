// Unit checks of the pieces of the growth model, in one executable to keep
// compile time down:
//  1. the consistent tangent dP/dF against central finite differences of P,
//     and P against finite differences of the energy (2D and 3D);
//  2. the grown state F = G is stress free for any N and s;
//  3. the rate schedule: with constant h the time integral is exact;
//  4. the surface distance: R-tree query = brute force over all faces,
//     and the distance to a refined disk converges to 1 - |x|;
//  5. the disk map's linear algebra: the Beltrami solver's face matrix for
//     the coefficient of a map equals the surface's cotangent Laplacian,
//     a P1 map solves its own Beltrami system, and the CHOLMOD Dirichlet
//     solver reproduces linear functions exactly;
//  6. adaptive refinement: a linear field survives refine and coarsen with
//     SolutionTransfer exactly (Q1, Q2, 2D, 3D, three vectors at once), and
//     the strategy refines where any criterion asks and coarsens only where
//     all allow it;
//  7. the geodesic sulcal depth of a dented sphere converges to the arc
//     length from the dent's rim, at first order, and its local
//     gyrification index at the dent's centre to the kernel mean of the
//     area ratio 1 / cos θ of the dent over the hull's flat face, and does
//     not depend on how the hull is triangulated (to round-off);
//  8. Taubin smoothing of a rough sphere damps the roughness and keeps the
//     volume, where Laplacian smoothing of as many passes shrinks it;
//  9. the local width of the surface across a slot between two spheres
//     is the slot's width, and √2 R on the sphere elsewhere.

#include <deal.II/base/function_lib.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/geometry/initial_refinement.h>
#include <sulcus/geometry/local_width.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/morph/analytic_surface.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/morph/fixed_pattern_solver.h>
#include <sulcus/morph/geodesic_depth.h>
#include <sulcus/morph/local_gyrification.h>
#include <sulcus/morph/similarity.h>
#include <sulcus/morph/surface_statistics.h>
#include <sulcus/physics/growth_law.h>
#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/refinement/refinement_strategy.h>
#include <sulcus/refinement/solution_transfer.h>
#include <sulcus/surface/surface_smoothing.h>

#include <random>

#include "../tests.h"

using namespace dealii;
using namespace sulcus;

namespace
{
  std::mt19937 rng(42);

  double
  uniform(const double a, const double b)
  {
    return a + (b - a) * (rng() / 4294967296.0);
  }

  template <int dim>
  Tensor<2, dim>
  random_F()
  {
    Tensor<2, dim> F;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        F[i][j] = (i == j ? 1. : 0.) + uniform(-0.3, 0.3);
    return F;
  }

  template <int dim>
  GrowthTensor<dim>
  random_G()
  {
    GrowthTensor<dim> G;
    G.stretch = uniform(1., 2.);
    for (unsigned int d = 0; d < dim; ++d)
      G.normal[d] = uniform(-1., 1.);
    G.normal /= G.normal.norm();
    return G;
  }

  template <int dim>
  void
  check_tangent()
  {
    double worst_P = 0., worst_C = 0.;
    for (unsigned int trial = 0; trial < 20; ++trial)
    {
      const Tensor<2, dim>    F  = random_F<dim>();
      const GrowthTensor<dim> G  = random_G<dim>();
      const double            mu = uniform(0.5, 3.), kappa = 5. * mu;
      MaterialResponse<dim>   r;
      AssertThrow(NeoHookeanGrowth<dim>::evaluate(F, G, mu, kappa, true, r),
                  ExcInternalError());
      const double eps = 1e-6;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = 0; l < dim; ++l)
        {
          Tensor<2, dim> Fp = F, Fm = F;
          Fp[k][l] += eps;
          Fm[k][l] -= eps;
          MaterialResponse<dim> rp, rm;
          NeoHookeanGrowth<dim>::evaluate(Fp, G, mu, kappa, false, rp);
          NeoHookeanGrowth<dim>::evaluate(Fm, G, mu, kappa, false, rm);
          const double dE = (rp.energy - rm.energy) / (2. * eps);
          worst_P = std::max(worst_P, std::abs(dE - r.P[k][l]) / r.P.norm());
          const Tensor<2, dim> dP = (rp.P - rm.P) / (2. * eps);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              worst_C = std::max(worst_C,
                                 std::abs(dP[i][j] - r.dP_dF[i][j][k][l])
                                   / r.dP_dF.norm());
        }
    }
    deallog << dim << "D: P vs dW/dF relative error < 1e-6: "
            << (worst_P < 1e-6 ? "yes" : "NO") << std::endl;
    deallog << dim << "D: dP/dF vs dP finite difference relative error < 1e-6: "
            << (worst_C < 1e-6 ? "yes" : "NO") << std::endl;
  }

  template <int dim>
  void
  check_grown_state_stress_free()
  {
    double worst = 0.;
    for (unsigned int trial = 0; trial < 20; ++trial)
    {
      const GrowthTensor<dim> G = random_G<dim>();
      MaterialResponse<dim>   r;
      NeoHookeanGrowth<dim>::evaluate(G.tensor(), G, 1., 5., false, r);
      worst = std::max(worst, r.P.norm() + std::abs(r.energy));
    }
    deallog << dim << "D: |P| + |W| at F = G below 1e-12: "
            << (worst < 1e-12 ? "yes" : "NO") << std::endl;
    // det A <= 0 is refused, not evaluated.
    Tensor<2, dim> F = unit_symmetric_tensor<dim>();
    F[0][0]          = -1.;
    MaterialResponse<dim> r;
    deallog
      << dim << "D: inverted F refused: "
      << (!NeoHookeanGrowth<dim>::evaluate(F, random_G<dim>(), 1., 5., false, r)
            ? "yes"
            : "NO")
      << std::endl;
  }

  void
  check_rate_schedule()
  {
    ParameterHandler prm;
    CorticalProfile::declare_parameters(prm);
    GrowthLaw<2>::declare_parameters(prm);
    ParameterReader reader(prm);
    reader.read_string("subsection Cortex\n set Thickness = 0.1\nend\n"
                       "subsection Growth\n set Schedule = rate\n"
                       " set Gray matter growth rate = 1.9\nend\n"
                       "subsection Perturbation\n set Amplitude = 0\nend\n",
                       "rate.prm");
    CorticalProfile profile;
    profile.parse_parameters(prm);
    GrowthLaw<2> law;
    law.parse_parameters(prm);
    double worst = 0.;
    for (const double t : {0.1, 0.5, 1.})
    {
      law.set_time(t, profile);
      for (const double d : {0., 0.05, 0.1, 0.2})
      {
        GrowthPoint<2> p;
        p.distance         = d;
        const double exact = std::exp(1.9 * t * profile.cortex_weight(d, 0.1));
        worst = std::max(worst, std::abs(law.stretch(p) - exact) / exact);
      }
    }
    deallog << "rate schedule with constant h exact to 1e-12: "
            << (worst < 1e-12 ? "yes" : "NO") << std::endl;
    law.set_time(1., profile);
    GrowthPoint<2> surface;
    deallog << "cortical stretch at t = 1: " << law.stretch(surface)
            << " (exp(1.9 sigma(0)) = " << std::exp(1.9 / (1. + std::exp(-10.)))
            << ")" << std::endl;
  }

  void
  check_distance()
  {
    ParameterHandler prm;
    Scene<2>::declare_parameters(prm);
    InitialRefinement::declare_parameters(prm);
    prm.enter_subsection("Scene");
    prm.enter_subsection("Ellipsoid");
    prm.set("Semi-axes", "1, 1");
    prm.leave_subsection();
    prm.leave_subsection();
    const auto scene = Scene<2>::create(prm);
    for (const unsigned int refinements : {2u, 3u, 4u, 5u})
    {
      parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
      scene->create_coarse_mesh(tria);
      tria.refine_global(refinements);
      SurfaceDistance<2> distance;
      distance.reinit(tria, scene->outer_surface_ids());
      double worst_brute = 0., worst_exact = 0.;
      for (unsigned int i = 0; i < 200; ++i)
      {
        const double   r = uniform(0., 0.99), a = uniform(0., 2. * M_PI);
        const Point<2> p(r * std::cos(a), r * std::sin(a));
        Tensor<1, 2>   n;
        const double   d     = distance.distance(p, &n);
        double         brute = 1e300;
        for (const auto &s : distance.simplices())
        {
          const Tensor<1, 2> ab = s[1] - s[0];
          double t = std::clamp(((p - s[0]) * ab) / ab.norm_square(), 0., 1.);
          brute    = std::min(brute, p.distance(s[0] + t * ab));
        }
        worst_brute = std::max(worst_brute, std::abs(d - brute));
        worst_exact = std::max(worst_exact, std::abs(d - (1. - r)));
      }
      deallog << "disk, " << distance.n_simplices()
              << " boundary segments: tree = brute force: "
              << (worst_brute < 1e-14 ? "yes" : "NO")
              << ", max |d - (1 - r)| = " << worst_exact << std::endl;
    }
  }

  /**
   * A sphere's triangles against brute force, for points inside (deep ones
   * too: the hierarchy's hardest case, where every face is nearly as close
   * as the nearest) and outside, with and without the facing condition.
   */
  void
  check_distance_3d()
  {
    const SurfaceMesh sphere
      = AnalyticSurface("sphere").mesh(TestMeshKind::regular, 4);
    std::vector<std::array<Point<3>, 3>> triangles;
    for (const auto &t : sphere.triangles)
      triangles.push_back({{sphere.vertices[t[0]],
                            sphere.vertices[t[1]],
                            sphere.vertices[t[2]]}});
    SurfaceDistance<3> surface;
    surface.reinit(triangles);
    const auto segment
      = [](const Point<3> &p, const Point<3> &a, const Point<3> &b)
    {
      const Tensor<1, 3> ab = b - a;
      return p.distance(
        a + std::clamp(((p - a) * ab) / ab.norm_square(), 0., 1.) * ab);
    };
    // By projection onto the plane and barycentric coordinates, else the
    // nearest edge: independent of the Voronoi-region formula of the code.
    const auto to_triangle
      = [&](const Point<3> &p, const std::array<Point<3>, 3> &t)
    {
      const Tensor<1, 3> n = cross_product_3d(t[1] - t[0], t[2] - t[0]);
      const Point<3>     x = p - ((p - t[0]) * n / n.norm_square()) * n;
      const double       a = cross_product_3d(t[1] - x, t[2] - x) * n;
      const double       b = cross_product_3d(t[2] - x, t[0] - x) * n;
      const double       c = cross_product_3d(t[0] - x, t[1] - x) * n;
      if (a >= 0. && b >= 0. && c >= 0.)
        return p.distance(x);
      return std::min({segment(p, t[0], t[1]),
                       segment(p, t[1], t[2]),
                       segment(p, t[2], t[0])});
    };
    const auto brute = [&](const Point<3> &p, const Tensor<1, 3> *facing)
    {
      double best = 1e300;
      for (const auto &t : triangles)
        if (facing == nullptr
            || cross_product_3d(t[1] - t[0], t[2] - t[0]) * *facing > 0.)
          best = std::min(best, to_triangle(p, t));
      return best;
    };
    double worst = 0., worst_facing = 0., worst_index = 0.;
    for (unsigned int i = 0; i < 300; ++i)
    {
      Tensor<1, 3> e({uniform(-1., 1.), uniform(-1., 1.), uniform(-1., 1.)});
      e /= e.norm();
      const Point<3> p(uniform(0., 1.3) * e);
      worst
        = std::max(worst, std::abs(surface.distance(p) - brute(p, nullptr)));
      worst_facing = std::max(worst_facing,
                              std::abs(p.distance(surface.closest_point(p, e))
                                       - brute(p, &e)));
      Point<3>          x;
      const std::size_t k = surface.nearest_simplex(p, x);
      worst_index         = std::max(worst_index,
                             std::abs(p.distance(x) - brute(p, nullptr))
                               + to_triangle(x, triangles[k]));
    }
    deallog << "sphere, " << surface.n_simplices()
            << " triangles: tree = brute force: "
            << (std::max({worst, worst_facing, worst_index}) < 1e-14 ? "yes"
                                                                     : "NO")
            << " (distance, facing closest point, nearest triangle)"
            << std::endl;
  }


  /** A jittered planar grid of n x n vertices on [0, 1]^2, two triangles a
   * cell. */
  std::pair<Triangles, PlanarMap>
  jittered_grid(const unsigned int n)
  {
    Triangles faces;
    PlanarMap z;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
      {
        const bool   inner = i > 0 && j > 0 && i + 1 < n && j + 1 < n;
        const double h     = 1. / (n - 1);
        z.emplace_back(i * h + (inner ? uniform(-0.2, 0.2) * h : 0.),
                       j * h + (inner ? uniform(-0.2, 0.2) * h : 0.));
        if (i + 1 < n && j + 1 < n)
        {
          const unsigned int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
          faces.push_back({{a, b, d}});
          faces.push_back({{a, d, c}});
        }
      }
    return {faces, z};
  }

  void
  check_disk_map_algebra()
  {
    // 1. Random planar triangles mapped to random surface triangles.
    Triangles one   = {{{0, 1, 2}}};
    double    worst = 0, scale = 0;
    for (unsigned int k = 0; k < 1000; ++k)
    {
      PlanarMap             z = {Complex(0, 0),
                                 Complex(uniform(0.5, 1.5), uniform(-0.3, 0.3)),
                                 Complex(uniform(-0.3, 0.3), uniform(0.5, 1.5))};
      std::vector<Point<3>> x;
      for (unsigned int v = 0; v < 3; ++v)
        x.emplace_back(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const auto lbs
        = beltrami_face_matrices(one, z, beltrami_coefficients(one, z, x), 1.);
      const auto cot = cotangent_face_matrices(one, x);
      for (unsigned int e = 0; e < 6; ++e)
      {
        worst = std::max(worst, std::abs(lbs[0][e] - cot[0][e]));
        scale = std::max(scale, std::abs(cot[0][e]));
      }
    }
    deallog << "Beltrami solver matrix for mu(z -> surface) = cotangent "
               "Laplacian of the surface, 1000 random triangles, relative "
               "error < 1e-10: "
            << (worst < 1e-10 * scale ? "yes" : "NO") << std::endl;

    // 2. A smooth planar map f, piecewise linear on a jittered grid: the
    // Beltrami system with f's own coefficient has f's coordinates in its
    // kernel at every interior vertex.
    const auto [faces, z] = jittered_grid(9);
    PlanarMap f(z.size());
    for (std::size_t v = 0; v < z.size(); ++v)
      f[v]
        = z[v] + 0.2 * z[v] * z[v] + Complex(0, 0.3) * std::conj(z[v]) * z[v];
    const auto          k = beltrami_face_matrices(faces,
                                          z,
                                          beltrami_coefficients(faces, z, f),
                                          1.);
    std::vector<double> rx(z.size(), 0.), ry(z.size(), 0.);
    const unsigned int  pair[6][2]
      = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
    for (std::size_t t = 0; t < faces.size(); ++t)
      for (unsigned int e = 0; e < 6; ++e)
      {
        const unsigned int a = faces[t][pair[e][0]], b = faces[t][pair[e][1]];
        rx[a] += k[t][e] * f[b].real(), ry[a] += k[t][e] * f[b].imag();
        if (a != b)
          rx[b] += k[t][e] * f[a].real(), ry[b] += k[t][e] * f[a].imag();
      }
    double residual = 0;
    for (unsigned int j = 1; j + 1 < 9; ++j)
      for (unsigned int i = 1; i + 1 < 9; ++i)
        residual = std::max(
          {residual, std::abs(rx[j * 9 + i]), std::abs(ry[j * 9 + i])});
    deallog << "a P1 map solves its own Beltrami system, residual < 1e-12: "
            << (residual < 1e-12 ? "yes" : "NO") << std::endl;

    // 3. Dirichlet data of a linear function on the boundary: the discrete
    // harmonic extension is that function, for any triangle weights.
    std::vector<unsigned int>          boundary;
    std::vector<std::array<double, 2>> values;
    for (unsigned int v = 0; v < z.size(); ++v)
    {
      const unsigned int i = v % 9, j = v / 9;
      if (i == 0 || j == 0 || i == 8 || j == 8)
      {
        boundary.push_back(v);
        values.push_back({{2 * z[v].real() - z[v].imag() + 1, z[v].imag()}});
      }
    }
    FixedPatternSolver    solver(faces, z.size(), boundary);
    std::vector<Point<3>> flat;
    for (const auto &w : z)
      flat.emplace_back(w.real(), w.imag(), 0.);
    solver.factorise(cotangent_face_matrices(faces, flat));
    const auto u     = solver.solve(values);
    double     error = 0;
    for (std::size_t v = 0; v < z.size(); ++v)
      error = std::max({error,
                        std::abs(u[v][0] - (2 * z[v].real() - z[v].imag() + 1)),
                        std::abs(u[v][1] - z[v].imag())});
    deallog << "CHOLMOD Dirichlet solve reproduces linear functions, "
            << solver.n_free() << " free vertices, error < 1e-12: "
            << (error < 1e-12 ? "yes" : "NO") << std::endl;
  }



  /**
   * The Wasserstein-1 distance of value distributions against exact values:
   * a shifted copy is as far as the shift (whatever the order), two values
   * against their mean half their spacing, and samples of different sizes.
   */
  void
  check_distribution_distance()
  {
    // Its own generator: the checks after this one draw from uniform().
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> value(-1, 0.8);
    std::vector<double>                    a, b;
    for (unsigned int k = 0; k < 1000; ++k)
      a.push_back(value(random));
    for (const double x : a)
      b.push_back(x + 0.125);
    std::reverse(b.begin(), b.end());
    deallog << "distribution distance of a copy shifted by 1/8: "
            << distribution_distance(a, b) << std::endl;
    deallog << "{0, 1} against {1/2, 1/2}: "
            << distribution_distance({0, 1}, {0.5, 0.5})
            << ", {0} against {0, 1}: " << distribution_distance({0}, {0, 1})
            << ", {-1, 1} against itself: "
            << distribution_distance({-1, 1}, {1, -1}) << std::endl;
  }


  /** u(X) = A X + b, different per vector k. */
  template <int dim>
  class LinearField : public Function<dim>
  {
  public:
    explicit LinearField(const unsigned int k)
        : Function<dim>(dim)
        , k(k)
    {
    }
    double
    value(const Point<dim> &p, const unsigned int c) const override
    {
      double v = 0.1 * (k + 1) + 0.05 * c;
      for (unsigned int d = 0; d < dim; ++d)
        v += (0.3 * (c + 1) - 0.2 * d + 0.1 * k) * p[d];
      return v;
    }

  private:
    unsigned int k;
  };

  template <int dim>
  void
  check_transfer(const unsigned int degree)
  {
    parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
    GridGenerator::hyper_cube(tria, -1., 1.);
    tria.refine_global(2);
    FESystem<dim>   fe(FE_Q<dim>(degree), dim);
    DoFHandler<dim> dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    std::vector<TrilinosWrappers::MPI::Vector>   u(3);
    std::vector<TrilinosWrappers::MPI::Vector *> pointers;
    for (unsigned int k = 0; k < 3; ++k)
    {
      u[k].reinit(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
      VectorTools::interpolate(dof_handler, LinearField<dim>(k), u[k]);
      pointers.push_back(&u[k]);
    }
    double error = 0.;
    for (unsigned int cycle = 0; cycle < 3; ++cycle)
    {
      for (const auto &cell : tria.active_cell_iterators())
      {
        const double r = uniform(0., 1.);
        if (r < 0.3)
          cell->set_refine_flag();
        else if (r > 0.6 && cell->level() > 1)
          cell->set_coarsen_flag();
      }
      tria.prepare_coarsening_and_refinement();
      refine_with_transfer<dim>(tria,
                                {{&dof_handler, pointers}},
                                [&]() { dof_handler.distribute_dofs(fe); });
      for (unsigned int k = 0; k < 3; ++k)
      {
        TrilinosWrappers::MPI::Vector exact(dof_handler.locally_owned_dofs(),
                                            MPI_COMM_WORLD);
        VectorTools::interpolate(dof_handler, LinearField<dim>(k), exact);
        exact -= u[k];
        error = std::max(error, exact.linfty_norm());
      }
    }
    deallog << dim << "D Q" << degree << ": linear field after 3 cycles of "
            << "random refine and coarsen (" << tria.n_global_active_cells()
            << " cells), max error < 1e-12: " << (error < 1e-12 ? "yes" : "NO")
            << std::endl;
  }

  void
  check_strategy()
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::hyper_cube(tria, -1., 1.);
    tria.refine_global(3);
    RefinementParameters prm;
    prm.maximum_level = 5;
    const RefinementStrategy<2> strategy(prm, 2);
    using Demand = RefinementStrategy<2>::Demand;
    // "left" asks for refinement at x < -0.5 and allows coarsening
    // elsewhere; "anything" allows coarsening everywhere.
    Demand left(tria.n_active_cells(), -1), anything(tria.n_active_cells(), -1);
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->center()[0] < -0.5)
        left[cell->active_cell_index()] = 1;
    strategy.mark(tria, {left, anything});
    unsigned int refined = 0, coarsened = 0, wrong = 0;
    for (const auto &cell : tria.active_cell_iterators())
    {
      refined += cell->refine_flag_set() ? 1 : 0;
      coarsened += cell->coarsen_flag_set() ? 1 : 0;
      wrong += (cell->center()[0] < -0.5) != bool(cell->refine_flag_set());
      wrong += cell->center()[0] < -0.5 && cell->coarsen_flag_set();
    }
    deallog << "strategy: refined where one criterion asks (" << refined
            << " of 64 cells), coarsened where all allow (" << coarsened
            << "), nowhere else: " << (wrong == 0 ? "yes" : "NO") << std::endl;
    Demand keep(tria.n_active_cells(), 0);
    strategy.mark(tria, {left, keep});
    coarsened = 0;
    for (const auto &cell : tria.active_cell_iterators())
      coarsened += cell->coarsen_flag_set() ? 1 : 0;
    deallog << "strategy: one criterion keeping a cell prevents coarsening: "
            << (coarsened == 0 ? "yes" : "NO") << std::endl;
  }


  /**
   * The unit sphere with its cap z > cos θ0 mirrored into the body (the
   * unit ball less the unit ball centred at 2 cos θ0 on the z axis): a
   * mirrored point that came from polar angle θ lies at the arc length
   * θ0 − θ from the rim along the dent, and at cos θ − cos θ0 below the
   * flat face of the hull; every point of the rest is on the hull. The
   * dent projects vertically onto that face (the nearest hull point of a
   * point within 0.6 of the axis), with the area ratio 1 / cos θ =
   * 1 / sqrt(1 − s²) at the distance s from the axis, so that the LGI of
   * kernel radius r < sin θ0 at the dent's centre is the kernel mean
   * ∫ w(s) s / sqrt(1 − s²) ds / ∫ w(s) s ds, w = (1 − s²/r²)².
   */
  void
  check_dented_sphere()
  {
    const double       theta0 = M_PI / 3, c0 = std::cos(theta0);
    const double       radius    = 0.5;
    double             exact_lgi = 0, kernel = 0;
    const unsigned int n_steps = 4000; // Simpson's rule
    for (unsigned int k = 0; k <= n_steps; ++k)
    {
      const double s = radius * k / n_steps;
      const double c = (k == 0 || k == n_steps) ? 1 : (k % 2 ? 4 : 2);
      const double w = std::pow(1 - s * s / (radius * radius), 2) * s;
      exact_lgi += c * w / std::sqrt(1 - s * s);
      kernel += c * w;
    }
    exact_lgi /= kernel;
    double last_max = 0, last_mean = 0;
    for (unsigned int level = 3; level <= 6; ++level)
    {
      SurfaceMesh sphere
        = AnalyticSurface("sphere").mesh(TestMeshKind::regular, level);
      std::vector<double> exact_geodesic, exact_euclidean;
      std::vector<char>   dented;
      for (auto &p : sphere.vertices)
      {
        dented.push_back(p[2] > c0);
        exact_geodesic.push_back(p[2] > c0 ? theta0 - std::acos(p[2]) : 0.);
        exact_euclidean.push_back(p[2] > c0 ? p[2] - c0 : 0.);
        if (p[2] > c0)
          p[2] = 2 * c0 - p[2];
      }
      const TriangleMesh        mesh(sphere, "dented sphere");
      const GlobalMeasures      g = global_measures(mesh);
      const std::vector<double> depth
        = geodesic_depth(mesh, g.sulcal_depth, 1e-9);
      double       max_error = 0, mean_error = 0, euclidean_error = 0;
      unsigned int n = 0;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const unsigned int i = mesh.input_index(v);
        if (!dented[i])
          continue;
        const double e = std::abs(depth[v] - exact_geodesic[i]);
        max_error      = std::max(max_error, e);
        mean_error += e;
        euclidean_error
          = std::max(euclidean_error,
                     std::abs(g.sulcal_depth[v] - exact_euclidean[i]));
        ++n;
      }
      mean_error /= n;
      deallog << "geodesic depth, dented sphere level " << level << ": "
              << mesh.n_faces() << " faces, " << n
              << " dented vertices, max error " << std::setprecision(3)
              << max_error << ", mean error " << mean_error;
      if (last_max > 0)
        deallog << " (rates " << std::log2(last_max / max_error) << ", "
                << std::log2(last_mean / mean_error) << ")";
      deallog << ", Euclidean depth max error " << euclidean_error
              << std::setprecision(6) << std::endl;

      // The dent's centre came from the north pole, the south pole is on
      // the hull.
      unsigned int centre = 0, south = 0;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const unsigned int i = mesh.input_index(v);
        if (exact_geodesic[i] > exact_geodesic[mesh.input_index(centre)])
          centre = v;
        if (mesh.vertex(v)[2] < mesh.vertex(south)[2])
          south = v;
      }
      const LocalGyrification lgi = local_gyrification(mesh, g.hull, radius);
      // The same hull triangulated otherwise (each triangle split at its
      // centroid), as the dent's flat floor is when the last bits of its
      // points change: the hull's area is clipped exactly to the cells, so
      // the LGI must not move beyond round-off (it moved by 1e-4 when the
      // triangles were subdivided and binned by centroid).
      std::vector<std::array<Point<3>, 3>> other;
      for (const auto &t : g.hull)
      {
        const Point<3> c = (t[0] + t[1] + t[2]) / 3.;
        for (unsigned int e = 0; e < 3; ++e)
          other.push_back({{t[e], t[(e + 1) % 3], c}});
      }
      const LocalGyrification again = local_gyrification(mesh, other, radius);
      double                  moved = 0;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
        moved = std::max(moved, std::abs(again.vertex[v] - lgi.vertex[v]));
      deallog << "local GI, dented sphere level " << level
              << ", hull triangulated otherwise: largest change < 1e-10: "
              << (moved < 1e-10 ? "yes" : "NO") << std::endl;
      // A tolerance against the exact value: the cells of width r/8 that
      // gather the areas limit the accuracy to about 1e-3.
      deallog << "local GI, dented sphere level " << level << ", r = " << radius
              << ": at the dent's centre " << std::setprecision(6)
              << lgi.vertex[centre] << " (exact " << exact_lgi
              << ", |error| < 0.005: "
              << (std::abs(lgi.vertex[centre] - exact_lgi) < 0.005 ? "yes"
                                                                   : "NO")
              << "), at the far pole " << lgi.vertex[south]
              << std::setprecision(6) << std::endl;
      last_max  = max_error;
      last_mean = mean_error;
    }
  }



  void
  check_smoothing()
  {
    const SurfaceMesh sphere
      = AnalyticSurface("sphere").mesh(TestMeshKind::regular, 4);
    const double exact_volume = TriangleMesh(sphere, "sphere").volume();
    // Radial roughness of ±2 % of the radius, pseudo-random per vertex:
    // the wavelength of one edge that a voxel surface has.
    SurfaceMesh rough = sphere;
    for (unsigned int v = 0; v < rough.vertices.size(); ++v)
    {
      const double xi = ((v * 2654435761u) % 1000u) / 500. - 1.;
      rough.vertices[v] *= 1. + 0.02 * xi;
    }
    const auto roughness = [](const std::vector<Point<3>> &x)
    {
      double mean = 0., square = 0.;
      for (const auto &p : x)
        mean += p.norm() / x.size();
      for (const auto &p : x)
        square += std::pow(p.norm() - mean, 2) / x.size();
      return std::sqrt(square);
    };
    const double before = roughness(rough.vertices);
    for (const Smoothing kind : {Smoothing::taubin, Smoothing::laplacian})
    {
      SurfaceMesh smoothed = rough;
      smooth_vertices(smoothed.vertices, smoothed.triangles, 10, kind);
      const double ratio = roughness(smoothed.vertices) / before;
      const double volume
        = TriangleMesh(smoothed, "smoothed").volume() / exact_volume - 1.;
      deallog << (kind == Smoothing::taubin ? "Taubin" : "Laplacian")
              << " smoothing, 10 passes on the rough level-4 sphere: "
              << "roughness x " << std::setprecision(2) << ratio
              << ", volume change " << std::setprecision(2) << 100. * volume
              << " %" << std::setprecision(6) << std::endl;
    }
  }


  void
  check_local_width()
  {
    // Two unit spheres 0.1 apart: a slot whose narrowest part is between
    // the facing poles (1, 0, 0) and (1.1, 0, 0). At the far pole the
    // nearest surface facing the other way is its own sphere's equator,
    // √2 away (less the facets' chordal error).
    const SurfaceMesh sphere
      = AnalyticSurface("sphere").mesh(TestMeshKind::regular, 4);
    std::vector<std::array<Point<3>, 3>> simplices;
    for (const Point<3> shift : {Point<3>(), Point<3>(2.1, 0., 0.)})
      for (const auto &t : sphere.triangles)
        simplices.push_back({{sphere.vertices[t[0]] + shift,
                              sphere.vertices[t[1]] + shift,
                              sphere.vertices[t[2]] + shift}});
    SurfaceDistance<3> surface;
    surface.reinit(simplices);
    const Tensor<1, 3> e_x({1., 0., 0.});
    deallog << "local width of a slot 0.1 wide between two unit spheres: "
            << local_width(surface, Point<3>(1., 0., 0.), e_x)
            << ", at the far pole " << std::setprecision(3)
            << local_width(surface, Point<3>(-1., 0., 0.), -e_x)
            << " (sqrt 2 = 1.414)" << std::setprecision(6) << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog(3);
  check_tangent<2>();
  check_tangent<3>();
  check_grown_state_stress_free<2>();
  check_grown_state_stress_free<3>();
  check_rate_schedule();
  check_distance();
  check_disk_map_algebra();
  check_distribution_distance();
  check_transfer<2>(1);
  check_transfer<2>(2);
  check_transfer<3>(1);
  check_transfer<3>(2);
  check_strategy();
  check_dented_sphere();
  check_smoothing();
  check_local_width();
  check_distance_3d();
}
