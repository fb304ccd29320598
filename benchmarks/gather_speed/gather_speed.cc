// The exchange of the replicated contact surface at every explicit step:
// each rank's owned surface vertices as (index, x, y, z), gathered on every
// rank, by deal.II's Utilities::MPI::all_gather (serialised and compressed)
// and by all_gather_doubles() (one MPI_Allgatherv of raw doubles). Prints
// one CSV row per method and size: the median over 5 repeats of the time
// per call, and the check that both deliver the same numbers.
//
//   mpirun -np 2 sulcus-gather-speed [VERTICES...]
#include <deal.II/base/mpi.h>

#include <sulcus/base/mpi_gather.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

using namespace dealii;

namespace
{
  template <typename Gather>
  double
  median_seconds(const MPI_Comm comm, const unsigned int calls, Gather gather)
  {
    std::vector<double> times;
    for (unsigned int repeat = 0; repeat < 5; ++repeat)
    {
      MPI_Barrier(comm);
      const auto start = std::chrono::steady_clock::now();
      for (unsigned int c = 0; c < calls; ++c)
        gather();
      MPI_Barrier(comm);
      times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count()
        / calls);
    }
    std::sort(times.begin(), times.end());
    return times[2];
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const unsigned int        rank  = Utilities::MPI::this_mpi_process(comm);
  const unsigned int        ranks = Utilities::MPI::n_mpi_processes(comm);
  std::vector<unsigned int> sizes;
  for (int i = 1; i < argc; ++i)
    sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty())
    sizes = {5000, 25000, 100000};
  if (rank == 0)
    std::cout << "ranks,surface_vertices,method,seconds_per_call,same\n";
  for (const unsigned int n : sizes)
  {
    // This rank's share of the vertices, with coordinates that are not
    // all alike (the compression sees real numbers).
    std::vector<double> local;
    for (unsigned int v = rank; v < n; v += ranks)
      local.insert(local.end(),
                   {double(v), std::sin(0.1 * v), std::cos(0.3 * v), 1e-3 * v});
    std::vector<double> by_deal, by_raw;
    const double        t_deal = median_seconds(
      comm,
      20,
      [&]()
      {
        by_deal.clear();
        for (const auto &part : Utilities::MPI::all_gather(comm, local))
          by_deal.insert(by_deal.end(), part.begin(), part.end());
      });
    const double t_raw = median_seconds(
      comm, 20, [&]() { by_raw = sulcus::all_gather_doubles(comm, local); });
    if (rank == 0)
    {
      const bool same = by_deal == by_raw;
      std::cout << ranks << ',' << n << ",deal.II all_gather," << t_deal << ','
                << same << '\n'
                << ranks << ',' << n << ",all_gather_doubles," << t_raw << ','
                << same << '\n';
    }
  }
}
