#ifndef sulcus_solver_growth_problem_h
#define sulcus_solver_growth_problem_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/output/statistics.h>
#include <sulcus/physics/growth_law.h>
#include <sulcus/refinement/refinement_strategy.h>
#include <sulcus/solver/linear_solver.h>
#include <sulcus/solver/manufactured_solution.h>
#include <sulcus/solver/problem_parameters.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * The quasi-static growth of a soft two-layer solid (DESIGN.md §3-4): the
   * displacement u minimises ∫ det G W(F G⁻¹) dV at each t, with the growth
   * tensor G(X, t) given by the growth law. Total Lagrangian on a
   * parallel::distributed::Triangulation with Trilinos vectors; each step
   * in t is solved by Newton with the consistent tangent and a backtracking
   * line search, steps are cut back on failure or det F <= 0 (decided
   * collectively over all ranks) and grow after easy steps.
   */
  template <int dim>
  class GrowthProblem
  {
  public:
    /**
     * @p prm must hold the parsed parameter file: the growth law (which
     * depends on dim) is parsed from it here.
     */
    GrowthProblem(const ProblemParameters &parameters,
                  ParameterHandler        &prm,
                  const std::string       &output_directory,
                  std::ostream            &screen);

    ~GrowthProblem();

    /**
     * Grow from t = 0 to the end time. Returns an empty string on success,
     * or, if step control could not recover, what went wrong (after writing
     * the last good state). It does not throw for that, so that the timers
     * and MPI can finish cleanly before the caller reports the failure.
     */
    std::string
    run();

    /**
     * Build the mesh (import, initial refinement, quality report) and write
     * it with the initial fields and outer surface, without growing: for
     * checking a mesh before an expensive run (sulcus --mesh-only).
     */
    void
    write_mesh();

  private:
    /** Sums and extremes of one pass over the cells. */
    struct Assembly
    {
      bool   valid  = true;
      double energy = 0.;
      /** E + η/(2Δt)|u - u_n|²_M - ∫ b·u: R is its gradient. */
      double potential     = 0.;
      double min_J         = 1.;
      double residual_norm = 0.;
    };

    /** What one Newton solve did. */
    struct NewtonResult
    {
      bool         converged         = false;
      unsigned int iterations        = 0;
      unsigned int linear_iterations = 0;
      std::string  failure;
    };

    /**
     * Start the clock, build and report the mesh, the system and d, N at
     * the quadrature points for t = 0, and (if enabled) refine the initial
     * mesh adaptively: what run() and write_mesh() share.
     */
    void
    build_initial_state();
    void
    make_mesh();
    void
    setup_system();
    void
    compute_growth_points();

    /**
     * Assemble the residual (and, if @p with_matrix, the tangent) at the
     * ghosted state @p u for time t (growth law already set to t). Returns
     * validity (det A > 0 everywhere, reduced over ranks), energy, min J.
     */
    Assembly
    assemble(const TrilinosWrappers::MPI::Vector &u, bool with_matrix);

    NewtonResult
    solve_step(double t);

    /**
     * One Newton update from the state @p a at `solution` by the energy
     * globalisation (NewtonParameters::Globalisation): solve with the
     * tangent shifted by λM where needed, accept the first update that
     * keeps det F > 0 and decreases the incremental potential. On return
     * @p a is the accepted state, with its tangent. Returns an empty string
     * or why no update was found.
     */
    /**
     * The Newton solve of a step by SUNDIALS KINSOL from the state @p start
     * at `solution` (NewtonParameters::Globalisation::kinsol): KINSOL calls
     * assemble() for residuals and tangents and the linear solver for its
     * systems; a state with det F <= 0 is a recoverable failure, on which
     * KINSOL shortens its step. Converged when |R| <= @p tolerance in the
     * same 2-norm as the other globalisations.
     */
    NewtonResult
    kinsol_solve(const Assembly &start, double tolerance);

    std::string
    energy_update(Assembly                      &a,
                  double                         forcing,
                  TrilinosWrappers::MPI::Vector &update,
                  TrilinosWrappers::MPI::Vector &trial,
                  NewtonResult                  &result);

    /**
     * Largest nodal reaction |r_i| at the DoFs the scene constrains (the
     * 3-2-1 point supports of a free body, a symmetry plane, a clamped
     * base), from the residual assembled without constraints at the
     * current state. A free body under self-equilibrated growth has
     * statically determinate supports: its reactions must vanish to the
     * Newton tolerance, which checks that they do not constrain the
     * deformation.
     */
    double
    support_reaction();

    /** Assemble the mass matrix M of the tangent shift. */
    void
    assemble_mass_matrix();

    void
    postprocess_step(double t, unsigned int newton, unsigned int linear);

    void
    write_output(double t, bool final);

    void
    print_progress(double t) const;

    /**
     * Adapt the mesh at time @p t (RefinementParameters): mark cells by the
     * selected criteria, carry solution and history over, rebuild, and
     * re-equilibrate at the same t, reporting the energy before, after the
     * transfer and after re-equilibration (adaptation.csv). With
     * @p initial only the layer criterion for h(0) refines, nothing is
     * coarsened and nothing needs solving (u = 0). Returns whether the mesh
     * changed.
     */
    bool
    adapt_mesh(double t, bool initial);

    /**
     * After the mesh changed: fit the boundary to an imported surface,
     * recompute the distance to the surface, the system and d, N at the
     * new quadrature points.
     */
    void
    rebuild_after_refinement();

    /** Refine with the layer criterion for h(0) until it holds. */
    void
    adapt_initial_mesh();

    /** Impose the manufactured displacement at time t on the boundary. */
    void
    apply_manufactured_boundary_values(double t);

    /**
     * Move the time-dependent data to time @p t: the growth law, the growth
     * tensor of every quadrature point (evaluated once per step, not in
     * every assembly: the rate schedule integrates over τ at each point)
     * and, with a manufactured solution, its body force.
     */
    void
    set_time(double t);

    /** Body force of the manufactured solution at time t, per point. */
    void
    compute_body_forces(double t);

    double
    wall_time() const;

    ProblemParameters  prm;
    std::string        output_dir;
    MPI_Comm           comm;
    std::ostream      &screen;
    ConditionalOStream pcout;
    /** Parsed first: a bad entry must throw before any MPI object exists. */
    GrowthLaw<dim>            growth;
    ManufacturedSolution<dim> manufactured;
    TimerOutput               timer;

    Scene<dim> scene;

    parallel::distributed::Triangulation<dim> triangulation;
    FESystem<dim>                             fe;
    MappingQ<dim>                             mapping;
    QGauss<dim>                               quadrature;
    DoFHandler<dim>                           dof_handler;
    IndexSet                                  owned_dofs;
    IndexSet                                  relevant_dofs;
    AffineConstraints<double>                 constraints;
    TrilinosWrappers::SparseMatrix            tangent;
    /** Mass matrix for the shift of the energy globalisation. */
    TrilinosWrappers::SparseMatrix mass;
    TrilinosWrappers::MPI::Vector  residual;
    /**
     * The residual without constraints, assembled only while
     * support_reaction() asks for it (null otherwise).
     */
    TrilinosWrappers::MPI::Vector *unconstrained_residual = nullptr;
    /** Locally owned DoFs constrained by the scene (supports). */
    std::vector<types::global_dof_index>     support_dofs;
    TrilinosWrappers::MPI::Vector            solution;
    TrilinosWrappers::MPI::Vector            old_solution;
    TrilinosWrappers::MPI::Vector            older_solution;
    TrilinosWrappers::MPI::Vector            ghosted;
    TrilinosWrappers::MPI::Vector            ghosted_old;
    std::unique_ptr<LinearSolver<dim>>       linear_solver;
    std::unique_ptr<RefinementStrategy<dim>> refinement;
    /** One row per adaptation (rank 0 only). */
    std::ofstream adaptation_log;

    SurfaceDistance<dim>          distance;
    std::vector<GrowthPoint<dim>> growth_points;
    /** Body force of the manufactured solution at the quadrature points. */
    std::vector<Tensor<1, dim>> body_forces;
    /** Growth tensor at the quadrature points for the current time. */
    std::vector<GrowthTensor<dim>> growth_tensors;

    double       dt                     = 0.;
    double       dt_older               = 0.;
    unsigned int step                   = 0;
    unsigned int cutbacks               = 0;
    unsigned int steps_since_adaptation = 0;
    unsigned int last_newton            = 0;
    unsigned int last_linear            = 0;
    double       dissipated_energy      = 0.;
    /** Current shift λ of the energy globalisation (kept across steps). */
    double newton_shift = 0.;
    /** Smallest nonzero λ: 1e-4 of the ratio of mean diagonals of K, M. */
    double       minimum_shift      = 0.;
    double       last_energy        = 0.;
    double       last_min_J         = 1.;
    double       last_gi            = 1.;
    int          first_contact_step = -1;
    double       first_contact_t    = -1.;
    unsigned int output_counter     = 0;
    double       next_output_time   = 0.;

    std::vector<std::pair<double, std::string>> pvd_records;
    Statistics                                  statistics;
    std::chrono::steady_clock::time_point       start;
  };
} // namespace sulcus

#endif
