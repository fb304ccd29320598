#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/refinement/transfer_guard.h>

namespace sulcus
{
  namespace
  {
    template <int dim>
    bool
    all_valid(const std::vector<Tensor<2, dim>> &displacement_gradients)
    {
      for (const auto &grad : displacement_gradients)
        if (!(determinant(deformation_gradient(grad)) > 0.))
          return false;
      return true;
    }
  } // namespace



  template <int dim>
  TransferGuard<dim>::TransferGuard(const Mapping<dim>    &mapping,
                                    const DoFHandler<dim> &dof_handler,
                                    const Quadrature<dim> &quadrature,
                                    const TrilinosWrappers::MPI::Vector &u)
      : dof_handler(dof_handler)
      , u(u)
      , children(mapping,
                 dof_handler.get_fe(),
                 QIterated<dim>(QGauss<1>(dof_handler.get_fe().degree + 1), 2),
                 update_gradients)
      , parent(mapping, dof_handler.get_fe(), quadrature, update_gradients)
      , parent_dofs(dof_handler.get_fe().n_dofs_per_cell())
      , child_dofs(parent_dofs.size())
      , prolonged(parent_dofs.size())
  {
  }



  template <int dim>
  bool
  TransferGuard<dim>::may_refine(
    const typename Triangulation<dim>::cell_iterator &cell)
  {
    children.reinit(typename DoFHandler<dim>::active_cell_iterator(
      &dof_handler.get_triangulation(),
      cell->level(),
      cell->index(),
      &dof_handler));
    gradients.resize(children.n_quadrature_points);
    children[FEValuesExtractors::Vector(0)].get_function_gradients(u,
                                                                   gradients);
    return all_valid(gradients);
  }



  template <int dim>
  bool
  TransferGuard<dim>::may_coarsen(
    const typename Triangulation<dim>::cell_iterator &cell)
  {
    const typename DoFHandler<dim>::cell_iterator family(
      &dof_handler.get_triangulation(),
      cell->level(),
      cell->index(),
      &dof_handler);
    family->get_interpolated_dof_values(u, parent_dofs);
    const auto  &fe        = dof_handler.get_fe();
    const double tolerance = 0.01 * cell->diameter();
    for (unsigned int c = 0; c < cell->n_children(); ++c)
    {
      family->child(c)->get_dof_values(u, child_dofs);
      fe.get_prolongation_matrix(c).vmult(prolonged, parent_dofs);
      prolonged -= child_dofs;
      if (!(prolonged.linfty_norm() <= tolerance))
        return false;
    }
    // The parent is not active: its geometry only, with the interpolated
    // values as local degrees of freedom.
    parent.reinit(cell);
    gradients.assign(parent.n_quadrature_points, Tensor<2, dim>());
    for (unsigned int q = 0; q < parent.n_quadrature_points; ++q)
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        gradients[q][fe.system_to_component_index(i).first]
          += parent_dofs[i] * parent.shape_grad(i, q);
    return all_valid(gradients);
  }



  template class TransferGuard<2>;
  template class TransferGuard<3>;
} // namespace sulcus
