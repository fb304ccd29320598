#ifndef sulcus_solver_quasi_static_integrator_h
#define sulcus_solver_quasi_static_integrator_h

#include <sulcus/solver/newton_solver.h>
#include <sulcus/solver/solver_parameters.h>
#include <sulcus/solver/time_integrator.h>

#include <memory>
#include <optional>

namespace sulcus
{
  /**
   * `Time integration/Method = quasi-static`: each step in t is the
   * equilibrium of the incremental potential at t + Δt, solved by Newton
   * (NewtonSolver) from the linear extrapolation of the last two states.
   * A step that fails (Newton diverges, det F <= 0, decided over all
   * ranks) is cut back by half; after easy steps Δt grows. Too many
   * consecutive cut-backs, or a Δt below the minimum, end the stage with a
   * failure (exit code 3 after the last good state is written).
   */
  template <int dim>
  class QuasiStaticIntegrator : public TimeIntegrator<dim>
  {
  public:
    QuasiStaticIntegrator();
    ~QuasiStaticIntegrator() override;

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm) override;

    void
    initialize(const IntegratorAccess<dim> &access) override;

    void
    reinit() override;

    TrilinosWrappers::MPI::Vector &
    solution() override;

    std::vector<TrilinosWrappers::MPI::Vector *>
    state_vectors() override;

    Assembly
    start(double t0) override;

    StepReport
    advance(double t, double end) override;

    bool
    may_adapt() const override;

    Reequilibration
    reequilibrate(double t) override;

    void
    save_state(CheckpointRecord &record) const override;

    void
    load_state(const CheckpointRecord &record) override;

    std::size_t
    memory_consumption() const override;

  private:
    /**
     * Newton at time @p t for a step of length @p step from old_solution:
     * the model moved to t, the boundary values set, the start assembled
     * (from old_solution if the extrapolated guess is inverted).
     */
    NewtonResult
    solve_step(double t, double step);

    /**
     * Let the model update its configuration data (contact candidates) for
     * @p state, and rebuild the system if its couplings grew.
     */
    void
    prepare_step(const TrilinosWrappers::MPI::Vector &state,
                 const TrilinosWrappers::MPI::Vector *end = nullptr);

    NewtonParameters                     newton_prm;
    LinearSolverParameters               linear_prm;
    StepParameters                       step_prm;
    std::optional<IntegratorAccess<dim>> access;
    std::unique_ptr<NewtonSolver<dim>>   newton;
    TrilinosWrappers::MPI::Vector        u;
    TrilinosWrappers::MPI::Vector        old_solution;
    TrilinosWrappers::MPI::Vector        older_solution;
    double                               dt       = 0.;
    double                               dt_older = 0.;
    unsigned int                         steps    = 0;
    /** Cut-backs of the last accepted step. */
    unsigned int last_cutbacks = 0;
  };
} // namespace sulcus

#endif
