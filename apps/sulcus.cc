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

#include <sulcus/base/input_error.h>
#include <sulcus/base/parameter_reader.h>
#include <sulcus/base/tee_stream.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/simulator.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  using namespace sulcus;

  struct CommandLine
  {
    bool        print_parameters = false;
    bool        validate         = false;
    bool        mesh_only        = false;
    std::string output_dir;
    std::string file;
    RunOptions  run;
  };

  const char *const usage
    = "usage: sulcus [--print-parameters] [--validate] [--mesh-only] "
      "[--output-dir DIR] [--resume DIR] [--stop-after-step N] FILE.prm";

  /** The value of option argv[i] (which must have one), advancing i. */
  std::string
  option_value(const int argc, char **argv, int &i, const std::string &what)
  {
    if (i + 1 >= argc)
      throw InputError("<command line>",
                       0,
                       std::string(argv[i]) + " needs " + what);
    return argv[++i];
  }

  CommandLine
  parse_command_line(const int argc, char **argv)
  {
    CommandLine cl;
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--print-parameters")
        cl.print_parameters = true;
      else if (a == "--validate")
        cl.validate = true;
      else if (a == "--mesh-only")
        cl.mesh_only = true;
      else if (a == "--output-dir")
        cl.output_dir = option_value(argc, argv, i, "DIR");
      else if (a == "--resume")
        cl.run.resume = option_value(argc, argv, i, "DIR");
      else if (a == "--stop-after-step")
      {
        const std::string n = option_value(argc, argv, i, "N");
        if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos
            || n.size() > 9 || std::stoul(n) == 0)
          throw InputError("<command line>",
                           0,
                           "--stop-after-step needs a step number >= 1, not '"
                             + n + "'");
        cl.run.stop_after_step = std::stoul(n);
      }
      else if (a == "--help" || a == "-h")
        throw InputError("<command line>", 0, usage);
      else if (!a.empty() && a[0] == '-')
        throw InputError("<command line>", 0, "unknown option '" + a + "'");
      else if (cl.file.empty())
        cl.file = a;
      else
        throw InputError("<command line>",
                         0,
                         "more than one parameter file given ('" + cl.file
                           + "' and '" + a + "')");
    }
    if (cl.file.empty() && !cl.print_parameters)
      throw InputError("<command line>",
                       0,
                       std::string("no parameter file given; ") + usage);
    return cl;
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
  run_simulator(const ProblemParameters &parameters,
                ParameterHandler        &prm,
                const CommandLine       &cl,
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
      Simulator<dim> simulator(parameters, prm, output_dir, screen);
      try
      {
        simulator.rethrow_setup_error();
        if (!cl.validate && root)
        {
          std::filesystem::create_directories(output_dir);
          std::ofstream used(output_dir + "/parameters.prm");
          prm.print_parameters(used, ParameterHandler::ShortPRM);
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
  run(const ProblemParameters &parameters,
      ParameterHandler        &prm,
      const CommandLine       &cl,
      const std::string       &output_dir,
      const bool               root)
  {
    std::string failure;
    run_simulator<dim>(parameters, prm, cl, output_dir, root, failure);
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

  dealii::ParameterHandler prm;
  ProblemParameters::declare_parameters(prm);
  ParameterReader reader(prm);
  ProblemParameters::declare_moved_parameters(reader);
  try
  {
    const CommandLine cl = parse_command_line(argc, argv);
    if (cl.print_parameters)
    {
      if (root)
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
      return 0;
    }
    reader.read_file(cl.file);
    ProblemParameters parameters;
    parameters.parse_parameters(prm);

    std::string output_dir = cl.output_dir;
    if (output_dir.empty())
      output_dir = parameters.output_directory;
    if (output_dir.empty())
      output_dir = "output/" + std::filesystem::path(cl.file).stem().string();

    if (parameters.dimension == 2)
      run<2>(parameters, prm, cl, output_dir, root);
    else
      run<3>(parameters, prm, cl, output_dir, root);
  }
  catch (const InputError &e)
  {
    if (root)
      std::cerr << "sulcus: error: " << reader.locate(e).located_message()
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
