#ifndef sulcus_simulator_stage_h
#define sulcus_simulator_stage_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/model/model.h>
#include <sulcus/output/statistics.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class MeshAdaptor;
  template <int dim>
  struct Placement;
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

  /**
   * How a stage of a run begins and how long it grows: subsection `Stage`
   * of its parameters (doc/architecture.md, "Stages").
   */
  struct StageDescription
  {
    enum class Start
    {
      /**
       * A fresh, stress-free body on the stage's own scene (for a later
       * MRI, its mesh file), its clock from t = 0 (`Start = scene`).
       */
      scene,
      /**
       * The previous stage's state carried on unchanged: mesh,
       * displacement, per-point state, step control, the clock going on
       * ("carry everything"; the same run as one longer stage;
       * `Start = continue`).
       */
      previous,
      /**
       * The previous stage's deformed body as a new, stress-free reference
       * on the same mesh: its vertices moved by the displacement (exact for
       * Q1, without adaptivity), with the stage's own model and clock from
       * t = 0 (`Start = reset`; `Start = reset with stress` keeps the
       * stress, see keep_stress).
       */
      reset
    };

    /**
     * How a stage from its scene is placed onto the previous stage's
     * deformed outer surface (Registration).
     */
    enum class Registration
    {
      /** Where its scene puts it. */
      none,
      /** Rotated and translated (a half brain: translated in its plane). */
      rigid,
      /** Also scaled. */
      rigid_and_scale
    };

    Start        start        = Start::scene;
    Registration registration = Registration::none;
    double       end_time     = 1.;
    /**
     * A reset stage whose material points keep the elastic distortion
     * they had at the end of the previous stage as a pre-strain A₀
     * (`Start = reset with stress`): the continuous model on a new
     * reference, with the stage's own thickness and growth from t = 0.
     * Growth already done stays in the reference shape and in A₀
     * (doc/theory.md, "Stages and pre-strain").
     */
    bool keep_stress = false;

    static void
    declare_parameters(ParameterHandler &prm);

    /**
     * Read subsection `Stage` and the end time; @p first says whether this
     * is the first stage of the run.
     */
    void
    parse_parameters(ParameterHandler &prm, bool first);
  };



  /**
   * The folder of the own output of stage @p number (counted from 1) of a
   * run that writes to @p output_directory: that folder for stage 1,
   * `stage-N` in it for a later one (a stage that continues the previous
   * one writes into the previous one's instead).
   */
  std::string
  stage_directory(const std::string &output_directory, unsigned int number);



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
     * nothing for a continued one). A stage after the first is placed
     * onto the deformed outer surface of @p previous first, as its
     * Registration says.
     */
    void
    build(Stage *previous = nullptr);

    /**
     * The folder of the stage's own output (surfaces, solutions, mesh
     * quality): the run's output directory for the first stage and the
     * stages that continue it, `stage-N` in it for a later stage from its
     * scene. statistics.csv is the run's.
     */
    const std::string &
    output_directory() const;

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

    /**
     * Log the memory of the mesh's structures and the resident memory (now
     * and at its peak so far), per cell and summed over the ranks, with
     * @p when saying at which point of the run (`--mesh-only`: what the
     * mesh itself costs).
     */
    void
    report_memory(const std::string &when) const;

  private:
    void
    report_mesh() const;

    /**
     * Move the new coarse mesh onto the deformed outer surface of
     * @p previous (Registration) and log the fit.
     */
    void
    place_onto(Stage &previous);

    /**
     * Take over the mesh and scene of @p previous and move the mesh to
     * its deformed configuration (Start = reset). Returns the elastic
     * distortion of every material point of @p previous at its end if the
     * stage keeps the stress (indexed as MaterialPoints::index(), which
     * moving the vertices does not change), nothing otherwise.
     */
    std::vector<Tensor<2, dim>>
    take_deformed_mesh(Stage &previous);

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
    std::string                             directory;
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
    /** The placement of the coarse mesh (Placement::to_numbers()). */
    std::vector<double> placement;
    bool                resumed  = false;
    bool                stopped_ = false;
  };
} // namespace sulcus

#endif
