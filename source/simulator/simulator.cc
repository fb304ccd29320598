#include <deal.II/base/mpi.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/simulator/checkpoint.h>
#include <sulcus/simulator/simulator.h>
#include <sulcus/solver/time_integrator.h>

namespace sulcus
{
  namespace
  {
    /** The stages of a parameter file: one, from the scene, to End time. */
    std::vector<StageDescription>
    stages_of(ParameterHandler &prm)
    {
      StageDescription stage;
      stage.end_time = TimeIntegrator<2>::parse_end_time(prm);
      return {stage};
    }
  } // namespace



  template <int dim>
  Simulator<dim>::Simulator(const ProblemParameters &parameters,
                            ParameterHandler        &prm,
                            const std::string       &output_directory,
                            std::ostream            &screen)
      : Simulator(parameters, prm, stages_of(prm), output_directory, screen)
  {
  }



  template <int dim>
  Simulator<dim>::Simulator(const ProblemParameters             &parameters,
                            ParameterHandler                    &prm,
                            const std::vector<StageDescription> &stages,
                            const std::string &output_directory,
                            std::ostream      &screen)
      : parameters(parameters)
      , stages(stages)
      , context(MPI_COMM_WORLD, output_directory, screen)
  {
    AssertThrow(!stages.empty()
                  && stages.front().start == StageDescription::Start::scene,
                ExcMessage("the first stage must start from its scene"));
    // An input error of the dimension-dependent parameters is kept for
    // rethrow_setup_error(): thrown from here it would reach the timer's
    // destructor in flight (see there).
    try
    {
      current = std::make_unique<Stage<dim>>(
        0, stages.front(), this->parameters, prm, context);
    }
    catch (const InputError &)
    {
      setup_error = std::current_exception();
    }
  }



  template <int dim>
  void
  Simulator<dim>::rethrow_setup_error() const
  {
    if (setup_error)
      std::rethrow_exception(setup_error);
  }



  template <int dim>
  Simulator<dim>::~Simulator() = default;



  template <int dim>
  std::vector<std::string>
  Simulator<dim>::validate_files() const
  {
    return current->scene().validate_files(context.comm);
  }



  template <int dim>
  std::string
  Simulator<dim>::run(const RunOptions &options)
  {
    context.restart_clock();
    Statistics         statistics;
    unsigned int       step = 0;
    CheckpointSchedule checkpoints(parameters.checkpoint,
                                   options.stop_after_step);
    // The stage to resume in, and its checkpoint.
    unsigned int     first = 0;
    std::string      directory;
    CheckpointRecord record;
    if (!options.resume.empty())
    {
      directory = find_checkpoint(options.resume);
      record = CheckpointRecord::read(directory + "/" + checkpoint_record_name);
      first  = record.count("stage.index");
      step   = record.count("stage.step");
      if (first >= stages.size())
        throw InputError(directory + "/" + checkpoint_record_name,
                         0,
                         "the checkpoint is of stage " + std::to_string(first)
                           + ", the parameter file has "
                           + std::to_string(stages.size()) + " stage(s)");
    }
    for (unsigned int k = 0; k < stages.size(); ++k)
    {
      if (k > 0)
      {
        AssertThrow(stages[k].start == StageDescription::Start::previous,
                    ExcNotImplemented());
        current
          = std::make_unique<Stage<dim>>(k, stages[k], std::move(*current));
      }
      if (k < first)
        continue;
      if (k == first && !directory.empty())
      {
        current->resume(directory, record);
        // The wall-time cadence counts from the checkpoint, not from 0.
        checkpoints.written(context.wall_time());
      }
      else
        current->build();
      // Opened once the first mesh exists: a mesh the import refuses
      // leaves no statistics behind.
      if (k == first)
        statistics.open(context.output_directory + "/statistics.csv",
                        context.is_root(),
                        !directory.empty());
      const std::string failure = current->run(statistics, step, &checkpoints);
      if (!failure.empty())
        return failure;
      if (current->stopped())
      {
        context.pcout << "sulcus: stopped after step " << step
                      << " as asked; continue with --resume "
                      << context.output_directory << std::endl;
        return std::string();
      }
    }
    context.timer.print_summary();
    return std::string();
  }



  template <int dim>
  void
  Simulator<dim>::write_mesh()
  {
    context.restart_clock();
    current->build();
    current->write_initial_state();
  }



  template class Simulator<2>;
  template class Simulator<3>;
} // namespace sulcus
