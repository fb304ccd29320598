#ifndef sulcus_solver_time_integrator_h
#define sulcus_solver_time_integrator_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/base/plugins.h>
#include <sulcus/model/model.h>

#include <memory>
#include <string>
#include <vector>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class Scene;

  /** What an integrator works on (set by the Stage that runs it). */
  template <int dim>
  struct IntegratorAccess
  {
    Discretisation<dim>      &discretisation;
    Model<dim>               &model;
    const Scene<dim>         &scene;
    TimerOutput              &timer;
    const ConditionalOStream &pcout;
    /** Where an integrator writes its own records (explicit.csv). */
    const std::string &output_directory;

    /**
     * The run continues from a checkpoint: records are appended to (the
     * checkpoint restored them), not started anew.
     */
    bool resumed = false;
  };

  /** What one call of TimeIntegrator::advance() did. */
  struct StepReport
  {
    /** False: the step could not be taken; failure says why. */
    bool        accepted = false;
    std::string failure;
    /** The time reached and the length of the step that reached it. */
    double t  = 0.;
    double dt = 0.;
    /** Work of the accepted step and the cut-backs before it. */
    unsigned int newton_iterations = 0;
    unsigned int linear_iterations = 0;
    unsigned int cutbacks          = 0;
    /** Leapfrog steps of an explicit step (0 for Newton steps). */
    unsigned int explicit_steps = 0;
    /** The accepted state (energy, min det F). */
    Assembly state;
  };

  /** What TimeIntegrator::reequilibrate() did after a mesh change. */
  struct Reequilibration
  {
    /** Energy of the transferred state, and after re-equilibration. */
    double       transferred_energy  = 0.;
    double       equilibrated_energy = 0.;
    unsigned int newton_iterations   = 0;
    /** Empty, or why the state was kept as transferred. */
    std::string failure;
  };

  /**
   * How the state moves from t to the end of a stage: the quasi-static
   * Newton steps with step-size control today, an explicit damped dynamics
   * beside it (`Time integration/Method`). An integrator owns the
   * displacement and whatever history it needs (previous states,
   * velocities); the Stage transfers all of it under refinement
   * (state_vectors()) and runs the loop: postprocessing, output and
   * adaptivity between accepted steps. Each integrator is one file in
   * solver/ registered with SULCUS_REGISTER_TIME_INTEGRATOR.
   */
  template <int dim>
  class TimeIntegrator
  {
  public:
    virtual ~TimeIntegrator() = default;

    /** `Time integration/Method`, `End time` and every integrator's own. */
    static void
    declare_parameters(ParameterHandler &prm);

    /** The integrator that `Time integration/Method` names, parsed. */
    static std::unique_ptr<TimeIntegrator<dim>>
    create(ParameterHandler &prm);

    /** The end time of `Time integration/End time`. */
    static double
    parse_end_time(ParameterHandler &prm);

    virtual void
    parse_parameters(ParameterHandler &prm)
      = 0;

    /** Attach to the stage's discretisation and model (once). */
    virtual void
    initialize(const IntegratorAccess<dim> &access)
      = 0;

    /** The DoFs changed: reallocate (transferred vectors stay). */
    virtual void
    reinit()
      = 0;

    /** The displacement u (owned DoFs). */
    virtual TrilinosWrappers::MPI::Vector &
    solution()
      = 0;

    /** Every vector of the state, the displacement first. */
    virtual std::vector<TrilinosWrappers::MPI::Vector *>
    state_vectors() = 0;

    /** Evaluate the initial state at @p t0 (energy, min det F). */
    virtual Assembly
    start(double t0)
      = 0;

    /**
     * Take one step from @p t, not beyond @p end (with whatever retries
     * the method makes); a report that is not accepted ends the stage.
     */
    virtual StepReport
    advance(double t, double end)
      = 0;

    /**
     * Whether the state is smooth enough for a mesh change now (not while
     * it snaps from one branch to another).
     */
    virtual bool
    may_adapt() const = 0;

    /** After the mesh changed at @p t: restore a consistent state. */
    virtual Reequilibration
    reequilibrate(double t)
      = 0;

    /**
     * Write the integrator's own scalars (step control, the estimates it
     * keeps) to @p record, under "integrator."; the vectors are saved as
     * state_vectors().
     */
    virtual void
    save_state(CheckpointRecord &record) const = 0;

    /**
     * Read what save_state() wrote. Called after reinit() on the restored
     * mesh, with the vectors in place, so that a resumed run and the run
     * that wrote the checkpoint continue from the same state.
     */
    virtual void
    load_state(const CheckpointRecord &record)
      = 0;

    /**
     * Bytes this rank's integrator holds: its vectors, matrices and
     * preconditioner (for the memory report, which sets them against the
     * mesh's).
     */
    virtual std::size_t
    memory_consumption() const = 0;
  };
} // namespace sulcus

#define SULCUS_REGISTER_TIME_INTEGRATOR(Class, name, description) \
  SULCUS_REGISTER_PLUGIN(::sulcus::TimeIntegrator, Class, name, description, 0)

#endif
