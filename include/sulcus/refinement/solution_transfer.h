#ifndef sulcus_refinement_solution_transfer_h
#define sulcus_refinement_solution_transfer_h

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /** Vectors of one DoFHandler that a refinement carries over. */
  template <int dim>
  struct TransferredVectors
  {
    const DoFHandler<dim>                       *dof_handler = nullptr;
    std::vector<TrilinosWrappers::MPI::Vector *> vectors;
  };

  /**
   * Execute the refine and coarsen flags of @p tria and carry the
   * (non-ghosted) vectors of @p fields over to the new mesh with
   * parallel::distributed::SolutionTransfer: interpolation from the
   * parents on refined cells, the children's values at the parent's
   * support points on coarsened ones (for discontinuous elements, the
   * parent's projection). In between, @p rebuild is called on the new
   * mesh: it must distribute the degrees of freedom of every DoFHandler of
   * @p fields (and may move boundary vertices or rebuild the system
   * first). On return every vector lives on the new locally owned index
   * set; hanging-node values are left for the caller's constraints.
   */
  template <int dim>
  void
  refine_with_transfer(parallel::distributed::Triangulation<dim>  &tria,
                       const std::vector<TransferredVectors<dim>> &fields,
                       const std::function<void()>                &rebuild);

  /**
   * Copies of the vectors of @p field with the ghost entries that the
   * cells of its DoFHandler read: what SolutionTransfer takes as input.
   */
  template <int dim>
  std::vector<TrilinosWrappers::MPI::Vector>
  ghosted_copies(const TransferredVectors<dim> &field);

  /**
   * Give the vectors of @p field what @p fill writes into vectors on the
   * owned DoFs of its (new) DoFHandler: the output of SolutionTransfer.
   */
  template <int dim>
  void
  refill(
    const TransferredVectors<dim> &field,
    const std::function<void(std::vector<TrilinosWrappers::MPI::Vector *> &)>
      &fill);
} // namespace sulcus

#endif
