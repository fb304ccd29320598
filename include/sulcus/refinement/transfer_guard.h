#ifndef sulcus_refinement_transfer_guard_h
#define sulcus_refinement_transfer_guard_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Whether refining a cell or coarsening a family would carry a valid
   * displacement @p u (ghosted) over to the new mesh. Near a crease the
   * field is far from what a coarser or finer interpolant sees:
   *
   * - refining samples the parent's field at its children's quadrature
   *   points, where det F may be <= 0 although it is positive at the
   *   parent's own points;
   * - coarsening replaces the children's values by the parent's
   *   interpolant, and the hanging nodes of a still-fine neighbour by that
   *   interpolant's edge values, which inverted cells in the disk runs
   *   (doc/adaptivity.md). A family may be coarsened only if its nodal
   *   values differ from what the parent represents by at most 1 % of the
   *   parent's diameter and the parent's interpolant is not inverted.
   *
   * The two functions serve as RefinementStrategy vetoes.
   */
  template <int dim>
  class TransferGuard
  {
  public:
    TransferGuard(const Mapping<dim>                  &mapping,
                  const DoFHandler<dim>               &dof_handler,
                  const Quadrature<dim>               &quadrature,
                  const TrilinosWrappers::MPI::Vector &u);

    /** det F > 0 at the children's quadrature points of the active cell. */
    bool
    may_refine(const typename Triangulation<dim>::cell_iterator &cell);

    /** The family of @p parent may be replaced by it (see above). */
    bool
    may_coarsen(const typename Triangulation<dim>::cell_iterator &parent);

  private:
    const DoFHandler<dim>               &dof_handler;
    const TrilinosWrappers::MPI::Vector &u;
    FEValues<dim>                        children;
    FEValues<dim>                        parent;
    std::vector<Tensor<2, dim>>          gradients;
    Vector<double>                       parent_dofs, child_dofs, prolonged;
  };
} // namespace sulcus

#endif
