/**
 * Checkpoint/restart inside one process per rank, so that it runs under
 * MPI too (the parameter-file cases of tests/restart start sulcus three
 * times, which one mpirun cannot do): for each case, a straight run that
 * writes checkpoints, a run stopped after step K (--stop-after-step) and
 * the same run resumed from its checkpoint (--resume). The resumed
 * statistics.csv must equal the straight one in every digit but the wall
 * time. unit_restart.mpirun=2.output is the same on 2 ranks: the printed
 * values must also equal those of 1 rank to the digits printed.
 */
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/simulator.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace sulcus;

namespace
{
  /** statistics.csv of @p dir without its wall_time_s column. */
  std::vector<std::string>
  rows_without_wall_time(const std::string &dir)
  {
    std::ifstream            in(dir + "/statistics.csv");
    std::vector<std::string> rows;
    int                      wall = -1;
    for (std::string line; std::getline(in, line);)
    {
      std::istringstream fields(line);
      std::string        kept, field;
      for (int c = 0; std::getline(fields, field, ','); ++c)
      {
        if (rows.empty() && field == "wall_time_s")
          wall = c;
        if (c != wall)
          kept += field + ',';
      }
      rows.push_back(kept);
    }
    return rows;
  }

  /** The last row's value in column @p name of @p dir's statistics. */
  std::string
  last_value(const std::string &dir, const std::string &name)
  {
    std::ifstream            in(dir + "/statistics.csv");
    std::vector<std::string> header, last;
    for (std::string line; std::getline(in, line);)
    {
      std::vector<std::string> fields;
      std::istringstream       row(line);
      for (std::string f; std::getline(row, f, ',');)
        fields.push_back(f);
      (header.empty() ? header : last) = fields;
    }
    for (unsigned int c = 0; c < header.size() && c < last.size(); ++c)
      if (header[c] == name)
        return last[c];
    return "?";
  }

  /** One run of @p text into @p dir with @p options. */
  template <int dim>
  void
  run(const std::string &text,
      const std::string &dir,
      const RunOptions  &options)
  {
    ParameterHandler prm;
    ProblemParameters::declare_parameters(prm);
    ParameterReader reader(prm);
    reader.read_string(text, "restart.prm");
    ProblemParameters parameters;
    parameters.parse_parameters(prm);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(MPI_COMM_WORLD);
    std::ostringstream screen;
    Simulator<dim>     simulator(parameters, prm, dir, screen);
    simulator.rethrow_setup_error();
    const std::string failure = simulator.run(options);
    if (!failure.empty())
      deallog << "run in " << dir << " failed: " << failure << std::endl;
  }

  template <int dim>
  void
  check(const std::string &name, const std::string &text, const unsigned int k)
  {
    const std::string straight = name + "-straight",
                      resumed  = name + "-resumed";
    // Records and checkpoints of an earlier run of this test would be
    // picked up by the stopped run.
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      for (const auto &dir : {straight, resumed})
        std::filesystem::remove_all(dir);
    run<dim>(text, straight, RunOptions());
    RunOptions stop;
    stop.stop_after_step = k;
    run<dim>(text, resumed, stop);
    RunOptions resume;
    resume.resume = resumed;
    run<dim>(text, resumed, resume);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    const auto a = rows_without_wall_time(straight);
    const auto b = rows_without_wall_time(resumed);
    deallog << name << ": stopped after step " << k << ", resumed; "
            << b.size() - 1 << " rows, identical to the straight run: "
            << (a == b ? "yes" : "NO")
            << "; at t = " << last_value(resumed, "t") << " elastic energy "
            << last_value(resumed, "elastic_energy") << ", GI "
            << last_value(resumed, "gyrification_index") << std::endl;
  }

  const char *const output_off = R"(
subsection Output
  set Interval       = 0
  set Write solution = false
  set Write surface  = false
  set Write PNG      = false
end
)";
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog(6);
  // The explicit damped dynamics of the disk, through the first steps of
  // contact (velocity, stable-step estimate and step scale restored), with
  // the mass scaling of the deformed cells (the masses of the state
  // written, not of the reference mesh).
  check<2>("explicit disk",
           std::string(R"(
set Dimension = 2
subsection Scene
  subsection Ellipsoid
    set Semi-axes = 1, 1
  end
end
subsection Mesh refinement
  set Global refinements      = 3
  set Cortex refinements      = 2
  set Cortex refinement depth = 3
end
subsection Cortex
  set Thickness = 0.05 - 0.03*t
end
subsection Growth
  set Schedule                = rate
  set Gray matter growth rate = 1.9
end
subsection Time integration
  set Method   = explicit
  set End time = 0.2
  subsection Explicit
    set Report interval            = 0.02
    set Mass scaling size          = 0.03
    set Mass scaling configuration = deformed
  end
end
subsection Checkpoint
  set Steps between checkpoints = 4
end
)") + output_off,
           4);
  // The quasi-static 3D ellipsoid with the energy globalisation and the
  // iterative solver (the Newton shift and the step control restored).
  check<3>("quasi-static ellipsoid",
           std::string(R"(
set Dimension = 3
subsection Scene
  subsection Ellipsoid
    set Semi-axes = 1, 0.8, 0.6
  end
end
subsection Mesh refinement
  set Global refinements = 2
  set Cortex refinements = 0
end
subsection Cortex
  set Thickness = 0.2
end
subsection Growth
  set Schedule                = rate
  set Gray matter growth rate = 1.9
end
subsection Newton
  set Globalisation = energy
end
subsection Time integration
  set End time     = 0.2
  set Initial step = 0.05
  set Maximum step = 0.05
  set Viscosity    = 1
end
subsection Checkpoint
  set Steps between checkpoints = 2
end
)") + output_off,
           2);
}
