#ifndef sulcus_simulator_run_context_h
#define sulcus_simulator_run_context_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <chrono>
#include <ostream>
#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * What every stage of a run shares: the communicator, the output
   * directory, the screen (rank 0 only), one TimerOutput with coarse
   * sections and the wall clock since the run started.
   */
  class RunContext
  {
  public:
    RunContext(MPI_Comm      comm,
               std::string   output_directory,
               std::ostream &screen);

    /** Seconds since construction or the last restart_clock(). */
    double
    wall_time() const;

    void
    restart_clock();

    /** Count @p seconds as already run (a run resumed from a checkpoint). */
    void
    add_to_clock(double seconds);

    /** Whether this is rank 0 (which writes the shared files). */
    bool
    is_root() const;

    MPI_Comm           comm;
    const std::string  output_directory;
    ConditionalOStream pcout;
    TimerOutput        timer;

  private:
    std::chrono::steady_clock::time_point start;
    double                                offset = 0.;
  };
} // namespace sulcus

#endif
