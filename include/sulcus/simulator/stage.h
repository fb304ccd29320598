#ifndef sulcus_simulator_stage_h
#define sulcus_simulator_stage_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/model/model.h>
#include <sulcus/output/statistics.h>

#include <memory>
#include <string>
#include <vector>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class MeshAdaptor;
  template <int dim>
  class PostprocessAccess;
  template <int dim>
  class PostprocessorList;
  template <int dim>
  class Scene;
  template <int dim>
  class TimeIntegrator;
  struct ProblemParameters;
  class CheckpointSchedule;
  class RunContext;
  struct StepReport;

  /** How a stage of a run begins and how long it grows. */
  struct StageDescription
  {
    enum class Start
    {
      /** A fresh, stress-free body on the scene's mesh. */
      scene,
      /**
       * The previous stage's state carried on unchanged: mesh,
       * displacement, per-point state, step control ("carry everything";
       * the same run as one longer stage).
       */
      previous
    };
    Start  start    = Start::scene;
    double end_time = 1.;
  };

  /**
   * One stage of a run: its scene, discretisation, model, time integrator,
   * postprocessors and (if enabled) mesh adaptor, and the loop that takes
   * the state from the stage's start to its end time — the step of the
   * integrator, then the postprocessors due, the progress line and the
   * adaptivity between accepted steps (doc/architecture.md). The Simulator
   * runs a sequence of them.
   */
  template <int dim>
  class Stage
  {
  public:
    /**
     * A stage that starts from @p scene: the scene, model, integrator and
     * postprocessors are parsed (before anything is built, so that a bad
     * entry is reported first); build() makes the mesh.
     */
    Stage(unsigned int             index,
          const StageDescription  &description,
          const ProblemParameters &parameters,
          ParameterHandler        &prm,
          RunContext              &context);

    /** A stage that carries on the state of @p previous. */
    Stage(unsigned int            index,
          const StageDescription &description,
          Stage                 &&previous);

    ~Stage();

    /**
     * Build the mesh (scene, initial refinement, quality report), the
     * system and the initial adaptive refinement (a stage from the scene;
     * nothing for a continued one).
     */
    void
    build();

    /**
     * Instead of build(): the mesh, the state and the step control of the
     * checkpoint in @p directory, whose record is @p record (doc/
     * architecture.md, "Checkpoints"). The scene's coarse mesh must be the
     * one the checkpoint was written on.
     */
    void
    resume(const std::string &directory, const CheckpointRecord &record);

    /**
     * Grow to the end time, writing statistics rows to @p statistics and
     * counting accepted steps in @p step (over the whole run), and
     * checkpoints when @p checkpoints says so. Returns an empty string, or
     * what went wrong if a step could not be taken (after writing the last
     * good state). After the checkpoint of `--stop-after-step` it returns
     * at once with stopped() true.
     */
    std::string
    run(Statistics         &statistics,
        unsigned int       &step,
        CheckpointSchedule *checkpoints = nullptr);

    /** Whether run() returned at the step of `--stop-after-step`. */
    bool
    stopped() const;

    /** Write the mesh with the initial fields and surface, no growth. */
    void
    write_initial_state();

    /** The scene (for --validate). */
    const Scene<dim> &
    scene() const;

  private:
    void
    report_mesh() const;

    /** Attach the model and the integrator to the new discretisation. */
    void
    attach(bool resumed);

    /**
     * The system on the mesh: model and integrator reinitialised, the
     * postprocessors and the mesh adaptor (if adaptive) set up.
     */
    void
    make_system(bool resumed);

    /** Write the checkpoint of accepted @p step (collective). */
    void
    write_checkpoint(unsigned int step, CheckpointSchedule &checkpoints);

    /**
     * Rebuild what depends on the configuration (contact lists, sparsity
     * pattern, preconditioner) from the state, and read every object's
     * scalars from @p record: done after writing a checkpoint and after
     * resuming from it, so that both runs continue from the same state.
     */
    void
    restore(const CheckpointRecord &record);

    /**
     * The mesh (made by the scene, not yet refined), as numbers to compare
     * on resume.
     */
    std::vector<double>
    coarse_fingerprint() const;

    /** The progress line of accepted step @p step. */
    void
    print_progress(unsigned int         step,
                   const StepReport    &report,
                   double               gi,
                   const StatisticsRow &row) const;

    unsigned int                            index;
    StageDescription                        description;
    const ProblemParameters                &parameters;
    RunContext                             &context;
    std::unique_ptr<Scene<dim>>             scene_;
    std::unique_ptr<Model<dim>>             model;
    std::unique_ptr<TimeIntegrator<dim>>    integrator;
    std::unique_ptr<PostprocessorList<dim>> postprocessors;
    std::unique_ptr<Discretisation<dim>>    disc;
    std::unique_ptr<PostprocessAccess<dim>> access;
    std::unique_ptr<MeshAdaptor<dim>>       adaptor;
    double                                  t     = 0.;
    double                                  t_end = 1.;
    Assembly                                state;
    /** coarse_fingerprint() of the stage's coarse mesh. */
    std::vector<double> coarse_print;
    bool                resumed  = false;
    bool                stopped_ = false;
  };
} // namespace sulcus

#endif
