#include <sulcus/base/mpi_gather.h>

#include <numeric>

namespace sulcus
{
  std::vector<double>
  all_gather_doubles(const MPI_Comm             comm,
                     const std::vector<double> &local,
                     std::vector<int>          *offsets)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const int          size    = static_cast<int>(local.size());
    std::vector<int>   sizes(n_ranks), starts(n_ranks + 1, 0);
    int                error
      = MPI_Allgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm);
    AssertThrowMPI(error);
    std::partial_sum(sizes.begin(), sizes.end(), starts.begin() + 1);
    std::vector<double> all(starts.back());
    error = MPI_Allgatherv(local.data(),
                           size,
                           MPI_DOUBLE,
                           all.data(),
                           sizes.data(),
                           starts.data(),
                           MPI_DOUBLE,
                           comm);
    AssertThrowMPI(error);
    if (offsets != nullptr)
      *offsets = std::move(starts);
    return all;
  }



  void
  broadcast_doubles(const MPI_Comm     comm,
                    double            *values,
                    const int          n,
                    const unsigned int root)
  {
    const int error = MPI_Bcast(values, n, MPI_DOUBLE, root, comm);
    AssertThrowMPI(error);
  }
} // namespace sulcus
