#ifndef sulcus_simulator_simulator_h
#define sulcus_simulator_simulator_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/run_context.h>
#include <sulcus/simulator/stage.h>
#include <sulcus/simulator/stage_input.h>

#include <deque>
#include <exception>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sulcus
{
  /** How a run starts and ends besides its parameter file (command line). */
  struct RunOptions
  {
    /**
     * Continue from this checkpoint, or from the newest one of this output
     * directory (`--resume`); empty: start from the scene.
     */
    std::string resume;
    /** Write a checkpoint after this accepted step and stop (0: never). */
    unsigned int stop_after_step = 0;
  };

  /**
   * The top level of a run: a sequence of stages, each starting from its
   * scene (placed onto the previous stage's result) or from the previous
   * stage's state, integrated to its end time and handed on
   * (doc/architecture.md, "Stages"); statistics.csv numbers the stages in
   * its `stage` column. Every stage is parsed in the constructor, before
   * any mesh exists, so that a bad entry of any stage stops the run at
   * once.
   */
  template <int dim>
  class Simulator
  {
  public:
    /** The stages of a parameter file (read_stages()). */
    Simulator(std::vector<StageInput> &stages,
              const std::string       &output_directory,
              std::ostream            &screen);

    /** @p prm holds the parsed parameter file of one stage. */
    Simulator(const ProblemParameters &parameters,
              ParameterHandler        &prm,
              const std::string       &output_directory,
              std::ostream            &screen);

    /**
     * A run of the given stages instead of the one the parameter file
     * describes (the first must start from the scene).
     */
    Simulator(const ProblemParameters             &parameters,
              ParameterHandler                    &prm,
              const std::vector<StageDescription> &stages,
              const std::string                   &output_directory,
              std::ostream                        &screen);

    ~Simulator();

    /**
     * Rethrow the InputError that constructing the first stage met (a
     * parameter a term or scene refuses), if any. Call it first.
     */
    void
    rethrow_setup_error() const;

    /** Check the files the scenes read (`sulcus --validate`). */
    std::vector<std::string>
    validate_files() const;

    /**
     * Run every stage. Returns an empty string on success, or, if step
     * control could not recover, what went wrong (after writing the last
     * good state). It does not throw for that, so that the timers and MPI
     * can finish cleanly before the caller reports the failure.
     * With @p options.resume the run continues from a checkpoint
     * (Stage::resume()): the stages before its stage are skipped, and the
     * records (statistics.csv, ...) go on from its step.
     */
    std::string
    run(const RunOptions &options = RunOptions());

    /**
     * Build the first stage's mesh and write it with the initial fields
     * and outer surface, without growing (`sulcus --mesh-only`).
     */
    void
    write_mesh();

  private:
    /**
     * Parse the stages: those from their scene are made here (the stage
     * with parameters parameters[k] from @p handlers[k], its errors located
     * by @p readers[k] if there is one).
     */
    void
    prepare(const std::vector<ParameterHandler *>      &handlers,
            const std::vector<const ParameterReader *> &readers);

    /** One per stage; a deque, since each Stage refers to its entry. */
    std::deque<ProblemParameters> parameters;
    std::vector<StageDescription> stages;
    RunContext                    context;
    /** The stages from their scene, parsed and not yet built. */
    std::vector<std::unique_ptr<Stage<dim>>> prepared;
    /** The stage being built or run (the first one after construction). */
    std::unique_ptr<Stage<dim>> current;
    /** An InputError met by the constructor, for rethrow_setup_error(). */
    std::exception_ptr setup_error;
  };
} // namespace sulcus

#endif
