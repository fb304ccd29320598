#ifndef sulcus_base_mpi_gather_h
#define sulcus_base_mpi_gather_h

#include <deal.II/base/mpi.h>

#include <vector>

namespace sulcus
{
  /**
   * Every rank's @p local, in rank order, on every rank: one
   * MPI_Allgatherv of raw doubles. deal.II's Utilities::MPI::all_gather
   * serialises and zlib-compresses each message, which is right for
   * objects sent once but cost a few percent of an explicit step when
   * the contact surface's coordinates went through it at every step.
   * Collective. @p offsets (if given) receives the start of each rank's
   * part, and one past the last.
   */
  std::vector<double>
  all_gather_doubles(MPI_Comm                   comm,
                     const std::vector<double> &local,
                     std::vector<int>          *offsets = nullptr);

  /** @p values of rank @p root on every rank (raw MPI_Bcast). Collective. */
  void
  broadcast_doubles(MPI_Comm comm, double *values, int n, unsigned int root);
} // namespace sulcus

#endif
