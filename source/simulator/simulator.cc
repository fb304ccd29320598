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
  Simulator<dim>::Simulator(std::vector<StageInput> &inputs,
                            const std::string       &output_directory,
                            std::ostream            &screen)
      : context(MPI_COMM_WORLD, output_directory, screen)
  {
    std::vector<ParameterHandler *>      handlers;
    std::vector<const ParameterReader *> readers;
    for (auto &input : inputs)
    {
      parameters.push_back(input.parameters);
      stages.push_back(input.description);
      handlers.push_back(input.prm.get());
      readers.push_back(input.reader.get());
    }
    prepare(handlers, readers);
  }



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
      : stages(stages)
      , context(MPI_COMM_WORLD, output_directory, screen)
  {
    AssertThrow(!stages.empty(), ExcMessage("a run has at least one stage"));
    for (unsigned int k = 0; k < stages.size(); ++k)
    {
      AssertThrow((k == 0)
                    == (stages[k].start == StageDescription::Start::scene),
                  ExcMessage("stages given without their parameters: the "
                             "first from its scene, the others continue"));
      this->parameters.push_back(parameters);
    }
    prepare(std::vector<ParameterHandler *>(stages.size(), &prm),
            std::vector<const ParameterReader *>(stages.size(), nullptr));
  }



  template <int dim>
  void
  Simulator<dim>::prepare(const std::vector<ParameterHandler *>      &handlers,
                          const std::vector<const ParameterReader *> &readers)
  {
    AssertThrow(!stages.empty()
                  && stages.front().start == StageDescription::Start::scene,
                ExcMessage("the first stage must start from its scene"));
    prepared.resize(stages.size());
    // An input error of the dimension-dependent parameters is kept for
    // rethrow_setup_error(): thrown from here it would reach the timer's
    // destructor in flight (see there).
    for (unsigned int k = 0; k < stages.size() && !setup_error; ++k)
      if (stages[k].start != StageDescription::Start::previous)
        try
        {
          prepared[k] = std::make_unique<Stage<dim>>(
            k, stages[k], parameters[k], *handlers[k], context);
        }
        catch (const InputError &e)
        {
          setup_error = std::make_exception_ptr(
            readers[k] != nullptr ? readers[k]->locate(e) : e);
        }
    current = std::move(prepared[0]);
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
    std::vector<std::string> lines
      = current->scene().validate_files(context.comm);
    for (unsigned int k = 1; k < stages.size(); ++k)
      if (prepared[k])
        for (const auto &line :
             prepared[k]->scene().validate_files(context.comm))
          lines.push_back("stage " + std::to_string(k + 1) + ": " + line);
    return lines;
  }



  template <int dim>
  std::string
  Simulator<dim>::run(const RunOptions &options)
  {
    context.restart_clock();
    Statistics         statistics;
    unsigned int       step = 0;
    CheckpointSchedule checkpoints(parameters.front().checkpoint,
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
    // The files of the later stages are read and checked now (the first
    // stage's at once by its build), not after hours of the stages before.
    for (unsigned int k = std::max(first, 1u); k < stages.size(); ++k)
      if (prepared[k])
        prepared[k]->scene().validate_files(context.comm);
    for (unsigned int k = 0; k < stages.size(); ++k)
    {
      // A stage from its scene is placed onto the previous stage's
      // surface, a reset one takes over its mesh: the previous stage is
      // kept until the new one is built.
      std::unique_ptr<Stage<dim>> previous;
      if (k > 0)
      {
        if (stages[k].start == StageDescription::Start::previous)
          current
            = std::make_unique<Stage<dim>>(k, stages[k], std::move(*current));
        else
        {
          previous = std::move(current);
          current  = std::move(prepared[k]);
        }
      }
      if (k < first)
        continue;
      if (stages.size() > 1)
      {
        const char *how
          = stages[k].start == StageDescription::Start::scene
              ? ", from its scene, t = 0 to "
            : stages[k].keep_stress
              ? ", from the previous stage's deformed, stressed body, t = 0 to "
            : stages[k].start == StageDescription::Start::reset
              ? ", from the previous stage's deformed body, t = 0 to "
              : ", continuing the previous stage to t = ";
        context.pcout << "sulcus: stage " << k + 1 << " of " << stages.size()
                      << how << stages[k].end_time << ", output in "
                      << current->output_directory() << std::endl;
      }
      if (k == first && !directory.empty())
      {
        current->resume(directory, record);
        // The wall-time cadence counts from the checkpoint, not from 0.
        checkpoints.written(context.wall_time());
      }
      else
        current->build(previous.get());
      previous.reset();
      // Opened once the first mesh exists: a mesh the import refuses
      // leaves no statistics behind.
      if (k == first)
        statistics.open(context.output_directory + "/statistics.csv",
                        context.is_root(),
                        !directory.empty());
      const std::string failure = current->run(statistics, step, &checkpoints);
      current->report_memory("after stage " + std::to_string(k + 1));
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
