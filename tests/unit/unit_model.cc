// Unit checks of the model layer and of its extension points
// (doc/architecture.md), in one executable:
//  1. a term registered here, in this file only, is picked up by the Model:
//     the summed potential, residual and tangent of all terms (elastic
//     growth, pseudo-viscosity, the test term with its non-local coupling)
//     agree with central finite differences, and the coupling it declared
//     is in the sparsity pattern;
//  2. a postprocessor registered here runs at its own cadence;
//  3. the per-point history (pre-strain) survives random refinement and
//     coarsening exactly for fields the element represents (Q1, Q2);
//  4. the pre-strain enters the elastic law as A = F A0 G^-1: an identity
//     pre-strain changes nothing, and a pre-strain equal to the growth
//     leaves the grown body stress free;
//  5. the stage driver: two stages, the second carrying the state of the
//     first, give the statistics of one long stage;
//  6. the self-contact term with active pairs (two blocks closer than the
//     skin, non-matching meshes): the same finite-difference consistency,
//     with and without the barrier, and the couplings of its candidate
//     pairs in the sparsity pattern;
//  7. the stable step of the explicit dynamics: the Lanczos estimate of
//     ω²_max against the tangent's largest eigenvalue (many iterations on
//     the assembled matrix), and leapfrog steps at the estimated stable
//     step stay bounded while twice that step blows up;
//  8. the matrix-free residual (MatrixFreeForce, the explicit runs' force)
//     equals the FEValues one up to round-off, on meshes with hanging
//     nodes, with and without a pre-strain, in 2D and 3D, Q1 and Q2;
//  9. the element frequency that picks the cells mass scaling makes
//     heavier, against LAPACK and the element eigenvalue theorem;
// 10. the contact barrier's hand-written stiffness β'' (which bounds the
//     explicit step) against Sacado's second derivative of its potential;
// 11. a state that inverts the cells at one vertex is refused, and the
//     message a cut-back prints names a cell that touches that vertex.

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>
#include <sulcus/refinement/solution_transfer.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/simulator.h>
#include <sulcus/solver/damped_dynamics.h>
#include <sulcus/solver/element_frequency.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Sacado.hpp>

// The contact law is internal to the contact term: checked here white-box.
#include "../../source/model/terms/contact_geometry.h"
#include "../tests.h"

using namespace dealii;
using namespace sulcus;

namespace
{
  /**
   * A test-only term: a spring of stiffness k between the x-displacements
   * of two distant vertices, E = k/2 (u_a - u_b)². It couples DoFs that
   * share no cell, so it exercises assemble_global() and coupled_dofs().
   * Serial only: it reads both DoFs from the local vector.
   */
  template <int dim>
  class TestSpringTerm : public Term<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Test spring");
      prm.declare_entry("Stiffness", "0", Patterns::Double(0.), "");
      prm.leave_subsection();
    }

    std::string
    name() const override
    {
      return "test spring";
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Test spring");
      k = prm.get_double("Stiffness");
      prm.leave_subsection();
    }

    void
    initialize(const ModelAccess<dim> &a) override
    {
      access = &a;
    }

    bool
    enabled() const override
    {
      return k > 0.;
    }

    void
    reinit() override
    {
      const auto &dofs    = access->discretisation.dof_handler;
      double      best[2] = {1e300, 1e300};
      for (const auto &cell : dofs.active_cell_iterators())
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int s = 0; s < 2; ++s)
          {
            Point<dim> target;
            target[0] = s == 0 ? -0.5 : 0.5;
            if (cell->vertex(v).distance(target) < best[s])
            {
              best[s] = cell->vertex(v).distance(target);
              ends[s] = cell->vertex_dof_index(v, 0);
            }
          }
    }

    bool
    assemble_global(const TrilinosWrappers::MPI::Vector &u,
                    const bool                           with_matrix,
                    const AddLocal                      &add,
                    double                              &energy) override
    {
      const double       stretch = u(ends[0]) - u(ends[1]);
      FullMatrix<double> m(2, 2);
      Vector<double>     r(2);
      r(0) = k * stretch;
      r(1) = -k * stretch;
      if (with_matrix)
      {
        m(0, 0) = m(1, 1) = k;
        m(0, 1) = m(1, 0) = -k;
      }
      add({ends[0], ends[1]}, m, r);
      energy += 0.5 * k * stretch * stretch;
      return true;
    }

    std::vector<std::vector<types::global_dof_index>>
    coupled_dofs() const override
    {
      return {{ends[0], ends[1]}};
    }

    double                  k       = 0.;
    const ModelAccess<dim> *access  = nullptr;
    types::global_dof_index ends[2] = {0, 0};
  };

  /** The steps at which the test-only postprocessor ran, by stage. */
  std::map<unsigned int, std::vector<unsigned int>> counted_steps;

  template <int dim>
  class TestCounter : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(prm,
                                                    "Test counter",
                                                    "a count of calls");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Test counter");
    }

    void
    execute(PostprocessAccess<dim> &,
            const StepInfo &info,
            StatisticsRow &) override
    {
      counted_steps[info.stage].push_back(info.step);
    }
  };
} // namespace

// The registrations: the whole of what adding a term or a postprocessor
// takes besides its class.
SULCUS_REGISTER_TERM(TestSpringTerm, "test spring", "a test spring.", 10)
SULCUS_REGISTER_POSTPROCESSOR(TestCounter, "test counter", "counts calls.", 5)

namespace
{
  std::mt19937 rng(7);

  double
  uniform(const double a, const double b)
  {
    return a + (b - a) * (rng() / 4294967296.0);
  }

  const char *const disk = R"(
set Dimension = 2
subsection Scene
  subsection Ellipsoid
    set Semi-axes = 1, 0.8
  end
end
subsection Mesh refinement
  set Global refinements = 3
  set Cortex refinements = 0
end
subsection Cortex
  set Thickness = 0.1
end
subsection Time integration
  set Viscosity = 1
end
subsection Test spring
  set Stiffness = 0.5
end
)";

  /** A parameter handler with every parameter of sulcus, and @p text. */
  void
  read(ParameterHandler &prm, const std::string &text)
  {
    ProblemParameters::declare_parameters(prm);
    ParameterReader reader(prm);
    reader.read_string(text, "test.prm");
  }

  /** The disk of @p text on one discretisation, with its model. */
  template <int dim>
  struct Setup
  {
    explicit Setup(const std::string &text, const unsigned int degree = 1)
        : timer(MPI_COMM_WORLD,
                screen,
                TimerOutput::never,
                TimerOutput::wall_times)
        , disc(MPI_COMM_WORLD, degree)
    {
      read(prm, text);
      parameters.parse_parameters(prm);
      scene = Scene<dim>::create(prm);
      model
        = std::make_unique<Model<dim>>(prm, parameters.profile, *scene, timer);
      scene->create_coarse_mesh(disc.triangulation);
      parameters.initial_refinement.apply(disc.triangulation, *scene, 0.1);
      disc.update_distance(*scene);
      disc.setup_dofs(*scene);
      model->initialize(disc);
      model->reinit();
    }

    ParameterHandler            prm;
    ProblemParameters           parameters;
    std::ostringstream          screen;
    TimerOutput                 timer;
    Discretisation<dim>         disc;
    std::unique_ptr<Scene<dim>> scene;
    std::unique_ptr<Model<dim>> model;
  };

  /** A random vector of amplitude @p a, zero at the constrained DoFs. */
  template <int dim>
  TrilinosWrappers::MPI::Vector
  random_vector(const Discretisation<dim> &disc, const double a)
  {
    TrilinosWrappers::MPI::Vector v;
    disc.reinit_owned(v);
    for (const auto i : disc.owned_dofs)
      v(i) = uniform(-a, a);
    v.compress(VectorOperation::insert);
    disc.constraints.set_zero(v);
    return v;
  }

  /**
   * Central differences (step @p eps) of the model of @p s at @p u along a
   * random direction: the tangent against the residual, the residual
   * against the potential. Returns the tangent at @p u.
   */
  template <int dim>
  std::unique_ptr<TrilinosWrappers::SparseMatrix>
  check_consistency(Setup<dim>                          &s,
                    const std::string                   &what,
                    const TrilinosWrappers::MPI::Vector &u,
                    const double                         eps)
  {
    Model<dim>                       &model = *s.model;
    TrilinosWrappers::SparsityPattern pattern;
    model.make_sparsity_pattern(pattern);
    auto tangent = std::make_unique<TrilinosWrappers::SparseMatrix>(pattern);
    TrilinosWrappers::MPI::Vector residual, r_plus, r_minus;
    for (auto *v : {&residual, &r_plus, &r_minus})
      s.disc.reinit_owned(*v);
    const Assembly a = model.assemble(u, residual, tangent.get());

    const TrilinosWrappers::MPI::Vector v = random_vector(s.disc, 1.);
    TrilinosWrappers::MPI::Vector       w = u;
    w.add(eps, v);
    const Assembly plus = model.assemble(w, r_plus, nullptr);
    w.add(-2. * eps, v);
    const Assembly                minus = model.assemble(w, r_minus, nullptr);
    TrilinosWrappers::MPI::Vector Kv(r_plus);
    tangent->vmult(Kv, v);
    r_plus -= r_minus;
    r_plus /= 2. * eps;
    r_plus -= Kv;
    const double tangent_error = r_plus.l2_norm() / Kv.l2_norm();
    const double dPi = (plus.potential - minus.potential) / (2. * eps);
    const double residual_error = std::abs(dPi - residual * v) / std::abs(dPi);
    deallog << what << ": valid state: " << (a.valid ? "yes" : "NO")
            << "; tangent = d residual, relative error < 1e-6: "
            << (tangent_error < 1e-6 ? "yes" : "NO")
            << "; residual = d potential, relative error < 1e-6: "
            << (residual_error < 1e-6 ? "yes" : "NO") << std::endl;
    return tangent;
  }

  void
  check_term_registration()
  {
    Setup<2>  s(disk);
    Model<2> &model = *s.model;
    deallog << "terms:";
    for (const auto &t : model.terms())
      deallog << " '" << t->name() << "'";
    deallog << std::endl;

    model.set_time(0.3, 0.01);
    model.set_previous_state(random_vector(s.disc, 1e-3));
    const auto tangent
      = check_consistency(s, "summed model", random_vector(s.disc, 1e-2), 1e-6);
    const auto &spring
      = dynamic_cast<const TestSpringTerm<2> &>(*model.terms().back());
    deallog << "the spring's coupling of two distant DoFs is in the tangent: "
            << (tangent->el(spring.ends[0], spring.ends[1]) == -spring.k ? "yes"
                                                                         : "NO")
            << std::endl;
  }

  /**
   * Two blocks closer than the skin, with different cells across (so that
   * slaves face the interiors, edges and vertices of the other block's
   * faces): the contact energy, residual and tangent are consistent, with
   * the plain quadratic penalty and with the C² onset of width @p onset
   * (a fraction of the skin δ; 1.9 makes the law cubic for φ > 0.05 δ,
   * which holds for the facing slaves at φ = 0.01 since δ < 0.2).
   */
  template <int dim>
  void
  check_contact(const std::string &onset, const std::string &barrier)
  {
    Setup<dim>  s("set Dimension = " + std::to_string(dim) + R"(
subsection Scene
  set Type = blocks
  subsection Blocks
    set Gap                = 0.01
    set Upper cells across = 5
  end
end
subsection Mesh refinement
  set Global refinements = )"
                 + std::to_string(dim == 2 ? 1 : 0) + R"(
  set Cortex refinements = 0
end
subsection Cortex
  set Thickness = 1000
end
subsection Contact
  set Enable  = true
  set Onset   = )"
                 + onset + R"(
  set Barrier = )"
                 + barrier + R"(
end
)");
    Model<dim> &model = *s.model;
    model.set_time(0., 0.);
    TrilinosWrappers::MPI::Vector zero;
    s.disc.reinit_owned(zero);
    model.prepare_step(zero);
    check_consistency(s,
                      std::to_string(dim)
                        + "D: two blocks closer than the contact skin, onset "
                        + onset + ", barrier " + barrier,
                      random_vector(s.disc, 1e-3),
                      1e-7);
    // Every facing vertex is in contact: 9 + 11 in 2D, 25 + 36 in 3D; in
    // 3D the edges of the two faces that cross at the gap are guarded. The
    // gap is within half the skin, so the barrier acts: a larger energy.
    for (const auto &term : model.terms())
      for (const auto &[column, value] : term->statistics())
        if (column == "contact_pairs" || column == "contact_edge_pairs"
            || column == "contact_energy")
          deallog << column << ": " << value << std::endl;
  }

  /** A linear field per component of the pre-strain. */
  template <int dim>
  Tensor<2, dim>
  linear_prestrain(const Point<dim> &x)
  {
    Tensor<2, dim> A;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        A[i][j] = (i == j ? 1. : 0.) + 0.1 * (i + 1) * x[0] - 0.05 * j * x[1];
    return A;
  }

  void
  check_history_transfer(const unsigned int degree)
  {
    // A flat mesh: SolutionTransfer carries fields in the cells' reference
    // coordinates, so on curved manifolds new vertices move off what the
    // parents' mapping represents.
    Setup<2>          s(disk);
    Discretisation<2> disc(MPI_COMM_WORLD, degree);
    GridGenerator::hyper_cube(disc.triangulation, -1., 1.);
    disc.triangulation.refine_global(2);
    disc.distance.reinit(disc.triangulation, {0});
    disc.dof_handler.distribute_dofs(disc.fe);
    MaterialPoints<2> points;
    const auto        fill = [&]()
    {
      points.reinit(disc.dof_handler,
                    disc.mapping,
                    disc.quadrature,
                    disc.distance,
                    s.model->growth());
    };
    fill();
    const auto at_points = [&](const auto &f)
    {
      FEValues<2> fe_values(disc.mapping,
                            disc.fe,
                            disc.quadrature,
                            update_quadrature_points);
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < disc.quadrature.size(); ++q)
            f(points.index(cell->active_cell_index(), q),
              fe_values.quadrature_point(q));
        }
    };
    std::vector<Tensor<2, 2>> A(disc.triangulation.n_active_cells()
                                * disc.quadrature.size());
    at_points([&](const unsigned int k, const Point<2> &x)
              { A[k] = linear_prestrain(x); });
    points.set_prestrain(A);
    for (unsigned int cycle = 0; cycle < 3; ++cycle)
    {
      for (const auto &cell : disc.triangulation.active_cell_iterators())
      {
        const double r = uniform(0., 1.);
        if (r < 0.3)
          cell->set_refine_flag();
        else if (r > 0.6 && cell->level() > 1)
          cell->set_coarsen_flag();
      }
      disc.triangulation.prepare_coarsening_and_refinement();
      HistoryTransfer<2> history(disc.dof_handler,
                                 disc.quadrature,
                                 degree,
                                 points);
      refine_with_transfer<2>(disc.triangulation,
                              {{&history.field_dof_handler(),
                                {&history.field()}}},
                              [&]()
                              {
                                history.distribute_dofs();
                                disc.dof_handler.distribute_dofs(disc.fe);
                                fill();
                              });
      history.finish(points);
    }
    double error = 0.;
    at_points(
      [&](const unsigned int k, const Point<2> &x)
      {
        error
          = std::max(error, (points.prestrain(k) - linear_prestrain(x)).norm());
      });
    deallog << "Q" << degree << ": a linear pre-strain after 3 cycles of "
            << "random refine and coarsen ("
            << disc.triangulation.n_global_active_cells()
            << " cells), max error < 1e-12: " << (error < 1e-12 ? "yes" : "NO")
            << std::endl;
  }

  void
  check_prestrain()
  {
    Setup<2>  s(disk);
    Model<2> &model = *s.model;
    model.set_time(0.5, 0.);
    TrilinosWrappers::MPI::Vector u, residual;
    s.disc.reinit_owned(residual);
    u                   = random_vector(s.disc, 1e-2);
    const Assembly bare = model.assemble(u, residual, nullptr);

    const unsigned int n = model.points().n_points();
    Tensor<2, 2>       identity;
    identity[0][0] = identity[1][1] = 1.;
    model.points().set_prestrain(std::vector<Tensor<2, 2>>(n, identity));
    const Assembly with_identity = model.assemble(u, residual, nullptr);
    deallog << "an identity pre-strain changes neither the energy nor the "
               "residual (relative 1e-14): "
            << (std::abs(with_identity.energy - bare.energy)
                      <= 1e-14 * std::abs(bare.energy)
                    && std::abs(with_identity.residual_norm
                                - bare.residual_norm)
                         <= 1e-14 * bare.residual_norm
                  ? "yes"
                  : "NO")
            << std::endl;

    // A0 = G: the elastic part F A0 G⁻¹ is the identity at u = 0.
    std::vector<Tensor<2, 2>> grown(n);
    for (unsigned int k = 0; k < n; ++k)
      grown[k] = model.points().growth(k).tensor();
    model.points().set_prestrain(grown);
    u                      = 0.;
    const Assembly relaxed = model.assemble(u, residual, nullptr);
    model.points().set_prestrain({});
    const Assembly stressed = model.assemble(u, residual, nullptr);
    deallog << "a pre-strain equal to the growth leaves the grown body "
               "stress free: energy "
            << (std::abs(relaxed.energy) < 1e-12 ? "0" : "NOT 0")
            << ", |R| / |R without it| < 1e-12: "
            << (relaxed.residual_norm < 1e-12 * stressed.residual_norm ? "yes"
                                                                       : "NO")
            << std::endl;
  }

  /** The rows of a statistics.csv: column name to values. */
  std::map<std::string, std::vector<double>>
  read_statistics(const std::string &file)
  {
    std::ifstream                              in(file);
    std::string                                line;
    std::vector<std::string>                   names;
    std::map<std::string, std::vector<double>> columns;
    std::getline(in, line);
    std::istringstream header(line);
    for (std::string n; std::getline(header, n, ',');)
      names.push_back(n);
    while (std::getline(in, line))
    {
      std::istringstream row(line);
      std::string        value;
      for (unsigned int c = 0;
           c < names.size() && std::getline(row, value, ',');
           ++c)
        columns[names[c]].push_back(value.empty() ? 0. : std::stod(value));
    }
    return columns;
  }

  void
  check_stages()
  {
    const std::string                          text = std::string(disk) + R"(
subsection Time integration
  set Initial step       = 0.025
  set Maximum step       = 0.025
  set Step growth factor = 1
end
subsection Linear solver
  set Type = direct
end
subsection Postprocessors
  subsection Test counter
    set Every = 3
  end
end
subsection Output
  set Write solution = false
  set Write surface  = false
end
)";
    std::map<std::string, std::vector<double>> results[2];
    for (unsigned int run = 0; run < 2; ++run)
    {
      ParameterHandler prm;
      read(prm, text);
      ProblemParameters parameters;
      parameters.parse_parameters(prm);
      std::vector<StageDescription> stages(run == 0 ? 1 : 2);
      stages[0].end_time = run == 0 ? 0.2 : 0.1;
      if (run == 1)
      {
        stages[1].start    = StageDescription::Start::previous;
        stages[1].end_time = 0.2;
      }
      const std::string dir = "stages-" + std::to_string(run);
      std::filesystem::create_directories(dir);
      std::ostringstream screen;
      counted_steps.clear();
      {
        Simulator<2>      simulator(parameters, prm, stages, dir, screen);
        const std::string failure = simulator.run();
        if (!failure.empty())
          deallog << "run " << run << " failed: " << failure << std::endl;
      }
      deallog << (run == 0 ? "one stage" : "two stages")
              << ", the test counter (every 3 steps) ran at steps:";
      for (const auto &[stage, steps] : counted_steps)
      {
        deallog << " stage " << stage << ":";
        for (const unsigned int k : steps)
          deallog << ' ' << k;
      }
      deallog << std::endl;
      results[run] = read_statistics(dir + "/statistics.csv");
    }
    const auto &one = results[0], &two = results[1];
    double      worst = 0.;
    const auto &e1 = one.at("elastic_energy"), &e2 = two.at("elastic_energy");
    for (unsigned int i = 0; i < std::min(e1.size(), e2.size()); ++i)
      worst = std::max(worst, std::abs(e1[i] - e2[i]) / std::abs(e1.back()));
    deallog << "rows: " << e1.size() << " and " << e2.size()
            << "; stage column of the two-stage run: "
            << two.at("stage").front() << " ... " << two.at("stage").back()
            << "; t at the end: " << one.at("t").back() << " and "
            << two.at("t").back()
            << "; elastic energy of every row equal to 1e-10: "
            << (e1.size() == e2.size() && worst < 1e-10 ? "yes" : "NO")
            << std::endl;
  }
  /**
   * ω²_max of M_L⁻¹ K by 400 power iterations on the assembled tangent
   * at the state the dynamics last evaluated (the reference the Lanczos
   * estimate is compared with).
   */
  template <int dim>
  double
  reference_frequency(Setup<dim>                          &s,
                      const TrilinosWrappers::MPI::Vector &u,
                      const TrilinosWrappers::MPI::Vector &mass)
  {
    TrilinosWrappers::SparsityPattern pattern;
    s.model->make_sparsity_pattern(pattern);
    TrilinosWrappers::SparseMatrix K(pattern);
    TrilinosWrappers::MPI::Vector  r, x = random_vector(s.disc, 1.), y;
    s.disc.reinit_owned(r);
    s.model->assemble(u, r, &K);
    // Power iterations on the symmetric M^-1/2 K M^-1/2, free DoFs only.
    TrilinosWrappers::MPI::Vector d = mass;
    for (const auto i : s.disc.owned_dofs)
      d(i) = (s.disc.constraints.is_constrained(i) || !(mass(i) > 0.))
               ? 0.
               : 1. / std::sqrt(mass(i));
    double lambda = 0.;
    y             = x;
    for (unsigned int k = 0; k < 400; ++k)
    {
      x /= x.l2_norm();
      y = x;
      y.scale(d);
      TrilinosWrappers::MPI::Vector Ky(y);
      K.vmult(Ky, y);
      Ky.scale(d);
      lambda = Ky * x;
      x      = Ky;
    }
    return lambda;
  }

  /**
   * Leapfrog of the dynamics of @p s from rest at @p u0 (near the
   * stress-free state) for @p steps steps of @p dt without damping (the
   * hardest case): the largest |u| relative to |u0|, or infinity once the
   * state became inadmissible (det F <= 0, non-finite force).
   */
  template <int dim>
  double
  amplitude_growth(Setup<dim>                          &s,
                   DampedDynamics<dim>                 &dynamics,
                   const TrilinosWrappers::MPI::Vector &u0,
                   const double                         dt,
                   const unsigned int                   steps)
  {
    TrilinosWrappers::MPI::Vector u = u0, v;
    s.disc.reinit_owned(v);
    double largest = 0.;
    for (unsigned int k = 0; k < steps; ++k)
    {
      if (!dynamics.evaluate(u, 0.).valid || !std::isfinite(u.l2_norm()))
        return std::numeric_limits<double>::infinity();
      largest = std::max(largest, u.l2_norm());
      dynamics.step(u, v, dt, 0.);
    }
    return largest / u0.l2_norm();
  }

  /**
   * The stable step of the explicit dynamics on the disk (the reference
   * configuration, every cell and the stiff cortex in it) released from a
   * small random displacement: the linear regime, where the leapfrog keeps
   * every mode bounded below the stable step and amplifies the highest
   * one by up to 14 per step at twice the step. The estimate is tight: 5 %
   * beyond it blows up too.
   */
  void
  check_failure_place()
  {
    Setup<2>                      s(disk);
    TrilinosWrappers::MPI::Vector u, residual;
    s.disc.reinit_owned(u);
    s.disc.reinit_owned(residual);
    // A vertex of an interior cell away from the pinned centre, pushed by
    // three cell widths: every cell around it turns over.
    Point<2>                             vertex;
    double                               width = 0.;
    std::vector<types::global_dof_index> dofs(s.disc.fe.n_dofs_per_cell());
    for (const auto &cell : s.disc.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && !cell->at_boundary()
          && cell->center().norm() > 0.4)
      {
        cell->get_dof_indices(dofs);
        vertex     = cell->vertex(0);
        width      = cell->diameter();
        u[dofs[0]] = 3. * width;
        break;
      }
    u.compress(VectorOperation::insert);
    const Assembly a = s.model->assemble(u, residual, nullptr);
    const Point<2> at(a.min_J_at[0], a.min_J_at[1]);
    deallog << "one vertex pushed through its cells: refused: "
            << (!a.valid && a.min_J < 0. ? "yes" : "NO")
            << "; the cell named touches it: "
            << (at.distance(vertex) < width ? "yes" : "NO") << "; \""
            << invalid_state_description(a, 2) << "\"" << std::endl;
  }



  void
  check_stable_step()
  {
    Setup<2>                      s(disk);
    DampedDynamics<2>             dynamics(s.disc, *s.model, s.timer);
    const double                  density = 0.01;
    TrilinosWrappers::MPI::Vector u0      = random_vector(s.disc, 1e-4), mass;
    s.disc.constraints.distribute(u0);
    s.disc.reinit_owned(mass);
    s.model->assemble_lumped_mass(mass);
    mass *= density;
    dynamics.reinit(density);
    const FrequencyEstimate e         = dynamics.estimate_frequency(u0, 0., 24);
    const double            reference = reference_frequency(s, u0, mass);
    deallog << "stable step: 24 Lanczos iterations, Ritz value within 1% of "
               "the largest eigenvalue of M^-1 K: "
            << (std::abs(e.ritz / reference - 1.) < 0.01 ? "yes" : "NO")
            << "; upper estimate above it and within 10%: "
            << (e.upper >= reference * (1. - 1e-8) && e.upper < 1.1 * reference
                  ? "yes"
                  : "NO")
            << std::endl;
    const double stable = 2. / std::sqrt(e.upper);
    for (const double factor : {1., 1.05, 2.})
    {
      const double growth
        = amplitude_growth(s, dynamics, u0, factor * stable, 400);
      deallog << "  400 undamped steps of " << factor
              << " x the estimated stable step: |u| "
              << (growth < 10. ? "stays within 10 |u0|" : "blows up")
              << std::endl;
    }
  }

  /**
   * The largest eigenvalue of M_L⁻¹ K for linear elasticity (shear
   * modulus 1, bulk modulus @p bulk_ratio, unit density, row-sum lumped
   * mass) on the whole of @p tria, built the way of the deal.II tutorials
   * (vector extractor, symmetric gradients) and solved by LAPACK: the
   * reference for ElementFrequency.
   */
  template <int dim>
  double
  exact_frequency(const Triangulation<dim> &tria, const double bulk_ratio)
  {
    const FESystem<dim> fe(FE_Q<dim>(1), dim);
    DoFHandler<dim>     dofs(tria);
    dofs.distribute_dofs(fe);
    const unsigned int  n = dofs.n_dofs(), m = fe.n_dofs_per_cell();
    const MappingQ<dim> mapping(1);
    FEValues<dim>       values(mapping,
                         fe,
                         QGauss<dim>(2),
                         update_values | update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector     u(0);
    FullMatrix<double>                   K(n, n);
    std::vector<double>                  mass(n, 0.);
    std::vector<types::global_dof_index> index(m);
    for (const auto &cell : dofs.active_cell_iterators())
    {
      values.reinit(cell);
      cell->get_dof_indices(index);
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
        for (unsigned int i = 0; i < m; ++i)
        {
          mass[index[i]] += values.shape_value(i, q) * values.JxW(q);
          for (unsigned int j = 0; j < m; ++j)
            K(index[i], index[j])
              += ((bulk_ratio - 2. / 3.) * values[u].divergence(i, q)
                    * values[u].divergence(j, q)
                  + 2. * values[u].symmetric_gradient(i, q)
                      * values[u].symmetric_gradient(j, q))
                 * values.JxW(q);
        }
    }
    LAPACKFullMatrix<double> A(n, n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        A(i, j) = K(i, j) / std::sqrt(mass[i] * mass[j]);
    Vector<double>     eigenvalues;
    FullMatrix<double> eigenvectors;
    A.compute_eigenvalues_symmetric(
      -1., 1e12, 1e-12, eigenvalues, eigenvectors);
    return *std::max_element(eigenvalues.begin(), eigenvalues.end());
  }

  /**
   * ElementFrequency, which picks the cells that mass scaling makes
   * heavier: on single cells (a square or cube, a sheared one, a flat
   * one, a distorted one) its ω²_e against the exact eigenvalue, and on a
   * mesh of distorted cells the element eigenvalue theorem it relies on,
   * ω²_max of the assembled mesh <= the largest ω²_e. The equivalent size
   * (edge of the cube of equal ω²) is what the log reports.
   */
  template <int dim>
  void
  check_element_frequency()
  {
    const double          bulk_ratio = 5.;
    const FESystem<dim>   fe(FE_Q<dim>(1), dim);
    const MappingQ<dim>   mapping(1);
    ElementFrequency<dim> frequency(mapping, fe, QGauss<dim>(2), bulk_ratio);
    const double          unit    = frequency.unit_cube_omega_square();
    const auto            cell_of = [](const std::vector<Point<dim>> &v)
    {
      auto tria = std::make_unique<Triangulation<dim>>();
      GridGenerator::general_cell(*tria, v);
      return tria;
    };
    // The unit cell's vertices in deal.II order, then mapped.
    std::vector<Point<dim>> cube;
    for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_cell; ++v)
      cube.push_back(GeometryInfo<dim>::unit_cell_vertex(v));
    const auto mapped = [&](const auto &f)
    {
      std::vector<Point<dim>> v;
      for (const auto &p : cube)
        v.push_back(f(p));
      return v;
    };
    const std::vector<std::pair<std::string, std::vector<Point<dim>>>> cells{
      {"unit", cube},
      {"edge 0.1",
       mapped([](const Point<dim> &p) { return Point<dim>(0.1 * p); })},
      {"sheared by 2",
       mapped(
         [](const Point<dim> &p)
         {
           Point<dim> q = p;
           q[0] += 2. * p[1];
           return q;
         })},
      {"flat 1:10",
       mapped(
         [](const Point<dim> &p)
         {
           Point<dim> q = p;
           q[dim - 1] *= 0.1;
           return q;
         })},
      {"distorted",
       mapped(
         [](const Point<dim> &p)
         {
           Point<dim> q = p;
           for (unsigned int d = 0; d < dim; ++d)
             q[d] += 0.3 * p[(d + 1) % dim] * p[d] - 0.2 * p[(d + 1) % dim];
           return q;
         })}};
    deallog << dim << "D element frequency (Q1, K = 5 mu): unit cube omega^2 "
            << unit << std::endl;
    // The meshes outlive the FEValues inside frequency.
    std::vector<std::unique_ptr<Triangulation<dim>>> meshes;
    for (const auto &[name, vertices] : cells)
    {
      const auto  &tria  = meshes.emplace_back(cell_of(vertices));
      const double mine  = frequency.omega_square(tria->begin_active());
      const double exact = exact_frequency(*tria, bulk_ratio);
      deallog << "  " << name << ": within 1e-3 of the exact eigenvalue: "
              << (std::abs(mine / exact - 1.) < 1e-3 ? "yes" : "NO")
              << "; acts like a cube of " << std::sqrt(unit / mine)
              << std::endl;
    }
    // A displaced cell: the unit cube moved by x = A X has the stiffness
    // of the cell A makes and the mass of the cube, so ω² = ω²(A cube)
    // det A for an affine map (its lumped mass is det A times the cube's).
    // Rigid motions leave ω² alone; an inverted cell keeps the cube's.
    const auto        &unit_cell = meshes.front()->begin_active();
    Tensor<2, dim>     rotation;
    const double       angle = 0.5;
    const unsigned int last  = dim - 1;
    for (unsigned int d = 0; d < dim; ++d)
      rotation[d][d] = 1.;
    rotation[0][0] = rotation[last][last] = std::cos(angle);
    rotation[0][last]                     = -std::sin(angle);
    rotation[last][0]                     = std::sin(angle);
    Tensor<2, dim> squash                 = unit_symmetric_tensor<dim>();
    squash[last][last]                    = 0.1;
    Tensor<2, dim> shear                  = unit_symmetric_tensor<dim>();
    shear[0][1]                           = 2.;
    Tensor<2, dim> mirror                 = unit_symmetric_tensor<dim>();
    mirror[0][0]                          = -1.;
    const std::vector<std::pair<std::string, Tensor<2, dim>>> maps{
      {"rotated", rotation},
      {"scaled by 0.1", 0.1 * unit_symmetric_tensor<dim>()},
      {"sheared by 2", shear},
      {"squashed to 1:10", squash},
      {"mirrored (inverted)", mirror}};
    for (const auto &[name, A] : maps)
    {
      Vector<double> displacement(fe.n_dofs_per_cell());
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto [c, node] = fe.system_to_component_index(i);
        displacement(i)      = (A * cube[node] - cube[node])[c];
      }
      const double deformed = frequency.omega_square(unit_cell, displacement);
      std::vector<Point<dim>> moved;
      for (const auto &p : cube)
        moved.emplace_back(determinant(A) > 0. ? Point<dim>(A * p) : p);
      const auto  &tria     = meshes.emplace_back(cell_of(moved));
      const double expected = frequency.omega_square(tria->begin_active())
                              * (determinant(A) > 0. ? determinant(A) : 1.);
      deallog << "  the unit cube " << name << ": omega^2 " << deformed
              << ", as the cell it becomes with the cube's mass: "
              << (std::abs(deformed / expected - 1.) < 1e-10 ? "yes" : "NO")
              << std::endl;
    }
    Triangulation<dim> &mesh
      = *meshes.emplace_back(std::make_unique<Triangulation<dim>>());
    GridGenerator::subdivided_hyper_cube(mesh, 3);
    GridTools::transform(
      [](const Point<dim> &p)
      {
        Point<dim> q = p;
        for (unsigned int d = 0; d < dim; ++d)
          q[d] += 0.15 * std::sin(3. * p[(d + 1) % dim] + d);
        return q;
      },
      mesh);
    double largest = 0.;
    for (const auto &cell : mesh.active_cell_iterators())
      largest = std::max(largest, frequency.omega_square(cell));
    const double assembled = exact_frequency(mesh, bulk_ratio);
    deallog << "  a distorted mesh of " << mesh.n_active_cells()
            << " cells: assembled omega^2_max <= largest cell's: "
            << (assembled <= largest * (1. + 1e-12) ? "yes" : "NO")
            << " (ratio " << assembled / largest << ")" << std::endl;
  }



  /**
   * The barrier's stiffness β''(φ) that the explicit step bound uses is
   * written by hand; Sacado differentiates the potential β(φ) twice. Also
   * the law's C² junction at φ = b (β, β', β'' vanish there) and its
   * growth towards contact.
   */
  void
  check_barrier_stiffness()
  {
    namespace contact    = sulcus::internal::contact;
    using AD1            = Sacado::Fad::SFad<double, 1>;
    using AD2            = Sacado::Fad::SFad<AD1, 1>;
    const double b       = 0.05;
    double       largest = 0.;
    for (const double x : {0.001, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99})
    {
      const AD2    phi(1, 0, AD1(1, 0, x * b));
      const AD2    beta = contact::barrier_potential<AD2>(phi, b);
      const double ad   = beta.dx(0).dx(0);
      const double mine = contact::barrier_stiffness(x * b, b);
      largest           = std::max(largest, std::abs(mine / ad - 1.));
    }
    const AD2 end(1, 0, AD1(1, 0, b * (1. - 1e-6)));
    const AD2 near_end = contact::barrier_potential<AD2>(end, b);
    deallog << "barrier: hand-written beta'' against Sacado at 8 gaps from "
               "0.001 b to 0.99 b, relative error < 1e-12: "
            << (largest < 1e-12 ? "yes" : "NO")
            << "; at (1 - 1e-6) b (they vanish as (1 - phi/b)^3, ^2, ^1) "
               "|beta| < 1e-10, |beta'| < 1e-10, |beta''| < 1e-5: "
            << (std::abs(near_end.val().val()) < 1e-10
                    && std::abs(near_end.dx(0).val()) < 1e-10
                    && std::abs(near_end.dx(0).dx(0)) < 1e-5
                  ? "yes"
                  : "NO")
            << "; beta'' at 0.01 b and 0.1 b: "
            << contact::barrier_stiffness(0.01 * b, b) << ", "
            << contact::barrier_stiffness(0.1 * b, b) << std::endl;
  }



  /**
   * The residual, energy and min J of a residual-only pass at a random
   * state, matrix-free and through FEValues.
   */
  template <int dim>
  void
  check_matrix_free(const unsigned int degree)
  {
    std::ostringstream text;
    text << "set Dimension = " << dim << R"(
subsection Scene
  subsection Ellipsoid
    set Semi-axes = )"
         << (dim == 2 ? "1, 0.8" : "1, 0.8, 0.6") << R"(
  end
end
subsection Mesh refinement
  set Global refinements  = )"
         << (dim == 2 ? 3 : 1) << R"(
  set Cortex refinements  = 1
  set Cortex refinement depth = 1
end
subsection Cortex
  set Thickness = 0.2
end
subsection Growth
  set Schedule                = rate
  set Gray matter growth rate = 1.9
end
)";
    Setup<dim>  s(text.str(), degree);
    Model<dim> &model = *s.model;
    model.set_time(0.3, 0.);
    unsigned int hanging = 0;
    for (const auto &line : s.disc.constraints.get_lines())
      hanging += line.entries.size() > 1 ? 1 : 0;
    TrilinosWrappers::MPI::Vector u = random_vector(s.disc, 5e-3), fe_r, mf_r;
    s.disc.constraints.distribute(u);
    s.disc.reinit_owned(fe_r);
    s.disc.reinit_owned(mf_r);
    const std::string name
      = std::to_string(dim) + "D Q" + std::to_string(degree);
    const auto compare = [&](const std::string &what)
    {
      model.use_matrix_free(false);
      const Assembly a = model.assemble(u, fe_r, nullptr);
      model.use_matrix_free(true);
      const Assembly b = model.assemble(u, mf_r, nullptr);
      mf_r -= fe_r;
      const double r_error = mf_r.linfty_norm() / fe_r.linfty_norm();
      deallog << name << ", " << what << ": matrix-free against FEValues, "
              << "residual (max norm) within 1e-12: "
              << (r_error < 1e-12 ? "yes" : "NO") << ", energy within 1e-13: "
              << (std::abs(b.energy - a.energy) < 1e-13 * a.energy ? "yes"
                                                                   : "NO")
              << ", min J within 1e-14: "
              << (std::abs(b.min_J - a.min_J) < 1e-14 ? "yes" : "NO")
              << ", both admissible: " << (a.valid && b.valid ? "yes" : "NO")
              << std::endl;
    };
    deallog << name << ": " << s.disc.triangulation.n_global_active_cells()
            << " cells, hanging-node constraints: "
            << (hanging > 0 ? "yes" : "NO") << std::endl;
    compare("no pre-strain");
    std::vector<Tensor<2, dim>> A0(model.points().n_points());
    for (auto &A : A0)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          A[i][j] = (i == j ? 1. : 0.) + uniform(-0.1, 0.1);
    model.points().set_prestrain(A0);
    compare("random pre-strain");
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog(6);
  check_term_registration();
  check_history_transfer(1);
  check_history_transfer(2);
  check_prestrain();
  check_stages();
  check_stable_step();
  check_failure_place();
  check_element_frequency<2>();
  check_element_frequency<3>();
  check_barrier_stiffness();
  for (const auto &[onset, barrier] :
       std::vector<std::pair<std::string, std::string>>{{"0", "0"},
                                                        {"0", "0.5"},
                                                        {"1.9", "0.5"}})
  {
    check_contact<2>(onset, barrier);
    check_contact<3>(onset, barrier);
  }
  for (const unsigned int degree : {1, 2})
  {
    check_matrix_free<2>(degree);
    check_matrix_free<3>(degree);
  }
}
