/**
 * sulcus: grow a two-layer brain through the folding instability.
 *
 *   sulcus [--print-parameters] [--validate] [--mesh-only] [--output-dir DIR]
 *          [--resume DIR] [--stop-after-step N] FILE.prm
 *
 * Exit codes: 0 done, 2 bad input (one line "sulcus: error: FILE:LINE: ..."),
 * 3 numerical failure after writing the last good state, 1 internal error.
 */

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/command_line.h>
#include <sulcus/base/input_error.h>
#include <sulcus/base/parameter_reader.h>
#include <sulcus/base/tee_stream.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/simulator.h>
#include <sulcus/simulator/stage_input.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  using namespace sulcus;

  /** What the command line asks for. */
  struct Invocation
  {
    bool        print_parameters = false;
    bool        validate         = false;
    bool        mesh_only        = false;
    std::string output_dir;
    std::string file;
    RunOptions  run;
  };

  const char *const usage
    = "sulcus [--print-parameters] [--validate] [--mesh-only] "
      "[--output-dir DIR] [--resume DIR] [--stop-after-step N] FILE.prm";

  /**
   * The command line, by the same rules as sulcus-morph's (an unknown
   * option, one given twice or without its value are errors).
   */
  Invocation
  parse_command_line(const int argc, char **argv)
  {
    const CommandLine cl(
      std::vector<std::string>(argv + 1, argv + argc),
      {"--print-parameters", "--validate", "--mesh-only", "--help"},
      {"--output-dir", "--resume", "--stop-after-step"});
    if (cl.has("--help"))
      throw InputError("<command line>", 0, std::string("usage: ") + usage);
    Invocation run;
    run.print_parameters    = cl.has("--print-parameters");
    run.validate            = cl.has("--validate");
    run.mesh_only           = cl.has("--mesh-only");
    run.output_dir          = cl.value("--output-dir", "");
    run.run.resume          = cl.value("--resume", "");
    run.run.stop_after_step = cl.integer("--stop-after-step", 0, 1, 999999999);
    if (!run.print_parameters)
    {
      cl.expect_positional(1, usage);
      run.file = cl.positional().front();
    }
    return run;
  }

  /**
   * Set up and run the simulator; a numerical failure comes back in
   * @p failure once the simulator (its timers, its MPI objects) is gone.
   * An input error found while running (a mesh file the import refuses) is
   * rethrown then too, so that the timer does not see an exception in
   * flight.
   */
  template <int dim>
  void
  run_simulator(std::vector<StageInput> &stages,
                const Invocation        &cl,
                const std::string       &output_dir,
                const bool               root,
                std::string             &failure)
  {
    TeeStream                screen(std::cout);
    std::exception_ptr       error;
    std::vector<std::string> report;
    {
      // Constructing the simulator parses the dimension-dependent
      // parameters, so --validate checks those too.
      Simulator<dim> simulator(stages, output_dir, screen);
      try
      {
        simulator.rethrow_setup_error();
        if (!cl.validate && root)
        {
          // The parameters each stage from its scene runs with, in its
          // folder (the first stage's is the output directory).
          for (const auto &stage : stages)
            if (stage.number == 1
                || stage.description.start != StageDescription::Start::previous)
            {
              const std::string folder
                = stage_directory(output_dir, stage.number);
              std::filesystem::create_directories(folder);
              std::ofstream used(folder + "/parameters.prm");
              stage.prm->print_parameters(used, ParameterHandler::ShortPRM);
            }
          screen.open_file(output_dir + "/log.txt", !cl.run.resume.empty());
        }
        MPI_Barrier(MPI_COMM_WORLD);
        if (cl.validate)
          report = simulator.validate_files();
        else if (cl.mesh_only)
          simulator.write_mesh();
        else
          failure = simulator.run(cl.run);
      }
      catch (const InputError &)
      {
        error = std::current_exception();
      }
    }
    if (error)
      std::rethrow_exception(error);
    if (cl.validate && root)
    {
      for (const auto &line : report)
        std::cout << "mesh import: " << line << std::endl;
      std::cout << "sulcus: " << cl.file << " is valid" << std::endl;
    }
  }



  /** Run in @p dim dimensions; throws NumericalFailure after the run. */
  template <int dim>
  void
  run(std::vector<StageInput> &stages,
      const Invocation        &cl,
      const std::string       &output_dir,
      const bool               root)
  {
    std::string failure;
    run_simulator<dim>(stages, cl, output_dir, root, failure);
    if (!failure.empty())
      throw NumericalFailure(failure);
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root
    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  // The stages of the file; the first one's reader locates the errors
  // found once they are parsed (those of later stages are located when
  // found).
  std::vector<StageInput> stages;
  try
  {
    const Invocation cl = parse_command_line(argc, argv);
    if (cl.print_parameters)
    {
      if (root)
        declared_parameters()->print_parameters(std::cout,
                                                dealii::ParameterHandler::PRM);
      return 0;
    }
    stages                              = read_stages(cl.file);
    const ProblemParameters &parameters = stages.front().parameters;

    std::string output_dir = cl.output_dir;
    if (output_dir.empty())
      output_dir = parameters.output_directory;
    if (output_dir.empty())
      output_dir = "output/" + std::filesystem::path(cl.file).stem().string();

    if (parameters.dimension == 2)
      run<2>(stages, cl, output_dir, root);
    else
      run<3>(stages, cl, output_dir, root);
  }
  catch (const InputError &e)
  {
    if (root)
      std::cerr << "sulcus: error: "
                << (stages.empty() ? e : stages.front().reader->locate(e))
                     .located_message()
                << std::endl;
    return 2;
  }
  catch (const NumericalFailure &e)
  {
    if (root)
      std::cerr << "sulcus: error: numerical failure: " << e.what()
                << std::endl;
    return 3;
  }
  catch (const std::exception &e)
  {
    std::cerr << "sulcus: error: internal error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
