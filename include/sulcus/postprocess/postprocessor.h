#ifndef sulcus_postprocess_postprocessor_h
#define sulcus_postprocess_postprocessor_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/base/plugins.h>
#include <sulcus/output/deformed_surface.h>
#include <sulcus/output/statistics.h>
#include <sulcus/solver/time_integrator.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class Model;
  template <int dim>
  class Scene;

  /** Where a postprocessor is called from. */
  struct StepInfo
  {
    /** Accepted steps of the run so far (0: the initial state). */
    unsigned int step = 0;
    /** Index of the stage in the run's sequence. */
    unsigned int stage = 0;
    double       t     = 0.;
    /** The step's report (none for the initial state). */
    const StepReport *report = nullptr;
    /** The state reached (energy, min det F). */
    Assembly state;
    /** This step reached the end of the stage. */
    bool last_step = false;
    /**
     * The last call of a stage: only the output postprocessors run
     * (the final surface and solution, also after a failure).
     */
    bool final = false;
    /** The stage ended because a step could not be taken. */
    bool failed = false;
  };

  /**
   * What postprocessors read: the stage's objects and the state, with the
   * ghosted displacement and the deformed outer surface (gathered on
   * rank 0) computed once per step however many postprocessors ask.
   */
  template <int dim>
  class PostprocessAccess
  {
  public:
    PostprocessAccess(const Discretisation<dim>           &discretisation,
                      Model<dim>                          &model,
                      const Scene<dim>                    &scene,
                      const TrilinosWrappers::MPI::Vector &solution,
                      const std::string                   &output_directory,
                      const ConditionalOStream            &pcout,
                      TimerOutput                         &timer,
                      std::function<double()>              wall_time);

    const Discretisation<dim> &discretisation;
    Model<dim>                &model;
    const Scene<dim>          &scene;
    /** The displacement (owned DoFs). */
    const TrilinosWrappers::MPI::Vector &solution;
    /**
     * A copy, not a reference: a continued stage takes this object over
     * from the stage that made it, and that stage (with its string) is
     * gone.
     */
    const std::string         output_directory;
    const ConditionalOStream &pcout;
    TimerOutput              &timer;
    /** Seconds since the run started. */
    const std::function<double()> wall_time;

    /** The displacement with ghosts (copied once per step). */
    const TrilinosWrappers::MPI::Vector &
    ghosted_solution();

    /** The deformed outer surface (rank 0; empty elsewhere). */
    const DeformedSurface<dim> &
    surface();

    /** Forget the state of the last step (called by the list). */
    void
    new_step();

  private:
    std::optional<TrilinosWrappers::MPI::Vector> ghosted;
    std::optional<DeformedSurface<dim>>          deformed;
  };

  /**
   * Something computed from the state between steps: columns of
   * statistics.csv, files (the solution, the deformed surface), a note
   * in the log. Each has its own cadence (every N steps, or output
   * times), so that a run of many cheap steps does not pay a surface
   * gather every step. Each postprocessor is one file in postprocess/
   * registered with SULCUS_REGISTER_POSTPROCESSOR; PostprocessorList runs
   * them in the order of their position.
   */
  template <int dim>
  class Postprocessor
  {
  public:
    virtual ~Postprocessor() = default;

    /** Read the postprocessor's own parameters (@p prm at the top). */
    virtual void
    parse_parameters(ParameterHandler &prm);

    /** Whether it is used in this run (after the stage exists). */
    virtual bool
    enabled(PostprocessAccess<dim> &access) const;

    /** Whether it runs for @p info. */
    virtual bool
    due(const StepInfo &info) const = 0;

    /** Compute, write, and fill its columns of @p row. */
    virtual void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow          &row)
      = 0;

    /**
     * Write what the postprocessor carries from step to step (output
     * counters, records of written files, whether a note was given) to
     * @p record, each key starting with @p prefix. Nothing by default.
     */
    virtual void
    save_state(CheckpointRecord &record, const std::string &prefix) const;

    /** Read what save_state() wrote. */
    virtual void
    load_state(const CheckpointRecord &record, const std::string &prefix);
  };



  /**
   * The cadence of a statistics postprocessor: `Every` steps of the
   * subsection `Postprocessors/<name>` (0: never), and always at the
   * initial state. What its subclasses share.
   */
  template <int dim>
  class StatisticsPostprocessor : public Postprocessor<dim>
  {
  public:
    /** Declare `Postprocessors/<name>/Every`. */
    static void
    declare_cadence(ParameterHandler  &prm,
                    const std::string &name,
                    const std::string &what);

    bool
    due(const StepInfo &info) const override;

  protected:
    void
    parse_cadence(ParameterHandler &prm, const std::string &name);

    unsigned int every = 1;
  };
} // namespace sulcus

#define SULCUS_REGISTER_POSTPROCESSOR(Class, name, description, position) \
  SULCUS_REGISTER_PLUGIN(                                                 \
    ::sulcus::Postprocessor, Class, name, description, position)

#endif
