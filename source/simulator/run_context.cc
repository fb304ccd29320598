#include <sulcus/simulator/run_context.h>

namespace sulcus
{
  RunContext::RunContext(const MPI_Comm comm,
                         std::string    output_directory,
                         std::ostream  &screen)
      : comm(comm)
      , output_directory(std::move(output_directory))
      , pcout(screen, Utilities::MPI::this_mpi_process(comm) == 0)
      , timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times)
      , start(std::chrono::steady_clock::now())
  {
  }



  double
  RunContext::wall_time() const
  {
    return offset
           + std::chrono::duration<double>(std::chrono::steady_clock::now()
                                           - start)
               .count();
  }



  void
  RunContext::restart_clock()
  {
    start  = std::chrono::steady_clock::now();
    offset = 0.;
  }



  void
  RunContext::add_to_clock(const double seconds)
  {
    offset += seconds;
  }



  bool
  RunContext::is_root() const
  {
    return Utilities::MPI::this_mpi_process(comm) == 0;
  }
} // namespace sulcus
