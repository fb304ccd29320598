#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>

#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>

namespace sulcus
{
  template <int dim>
  Discretisation<dim>::Discretisation(const MPI_Comm     comm,
                                      const unsigned int degree)
      : comm(comm)
      , degree(degree)
      , triangulation(comm,
                      Triangulation<dim>::limit_level_difference_at_vertices)
      , fe(FE_Q<dim>(degree), dim)
      , mapping(degree)
      , quadrature(degree + 1)
      , dof_handler(triangulation)
  {
  }



  template <int dim>
  Discretisation<dim>::~Discretisation()
  {
    dof_handler.clear();
  }



  template <int dim>
  void
  Discretisation<dim>::setup_dofs(Scene<dim> &scene)
  {
    dof_handler.distribute_dofs(fe);
    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);

    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    scene.add_displacement_constraints(dof_handler, constraints);
    constraints.close();

    AffineConstraints<double> supports(relevant_dofs);
    scene.add_displacement_constraints(dof_handler, supports);
    support_dofs.clear();
    for (const auto i : owned_dofs)
      if (supports.is_constrained(i))
        support_dofs.push_back(i);
  }



  template <int dim>
  void
  Discretisation<dim>::update_distance(const Scene<dim> &scene)
  {
    distance.reinit(triangulation, scene.outer_surface_ids());
  }



  template <int dim>
  void
  Discretisation<dim>::reinit_owned(TrilinosWrappers::MPI::Vector &v) const
  {
    v.reinit(owned_dofs, comm);
  }



  template <int dim>
  void
  Discretisation<dim>::reinit_ghosted(TrilinosWrappers::MPI::Vector &v) const
  {
    v.reinit(owned_dofs, relevant_dofs, comm);
  }



  template class Discretisation<2>;
  template class Discretisation<3>;
} // namespace sulcus
