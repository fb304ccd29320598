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

  /**
   * Execute the refine and coarsen flags of @p tria and carry the
   * (non-ghosted) @p vectors over to the new mesh with
   * parallel::distributed::SolutionTransfer: interpolation from the
   * parents on refined cells, the children's values at the parent's
   * support points on coarsened ones. In between, @p rebuild is called on
   * the new mesh: it must distribute the degrees of freedom of
   * @p dof_handler (and may move boundary vertices or rebuild the system
   * first). On return every vector lives on the new locally owned index set;
   * hanging-node values are left for the caller's constraints.
   */
  template <int dim>
  void
  refine_with_transfer(
    parallel::distributed::Triangulation<dim>          &tria,
    const DoFHandler<dim>                              &dof_handler,
    const std::vector<TrilinosWrappers::MPI::Vector *> &vectors,
    const std::function<void()>                        &rebuild);
} // namespace sulcus

#endif
