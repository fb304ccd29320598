#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>

#include <sulcus/refinement/solution_transfer.h>

namespace sulcus
{
  template <int dim>
  void
  refine_with_transfer(
    parallel::distributed::Triangulation<dim>          &tria,
    const DoFHandler<dim>                              &dof_handler,
    const std::vector<TrilinosWrappers::MPI::Vector *> &vectors,
    const std::function<void()>                        &rebuild)
  {
    using Vector = TrilinosWrappers::MPI::Vector;
    // The transfer reads values of ghost cells: it needs ghosted inputs.
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    std::vector<Vector>         ghosted(vectors.size());
    std::vector<const Vector *> inputs;
    for (unsigned int i = 0; i < vectors.size(); ++i)
    {
      ghosted[i].reinit(dof_handler.locally_owned_dofs(),
                        relevant,
                        tria.get_communicator());
      ghosted[i] = *vectors[i];
      inputs.push_back(&ghosted[i]);
    }

    parallel::distributed::SolutionTransfer<dim, Vector> transfer(dof_handler);
    transfer.prepare_for_coarsening_and_refinement(inputs);
    tria.execute_coarsening_and_refinement();
    rebuild();

    std::vector<Vector>   fresh(vectors.size());
    std::vector<Vector *> outputs;
    for (auto &v : fresh)
    {
      v.reinit(dof_handler.locally_owned_dofs(), tria.get_communicator());
      outputs.push_back(&v);
    }
    transfer.interpolate(outputs);
    for (unsigned int i = 0; i < vectors.size(); ++i)
    {
      vectors[i]->reinit(fresh[i]);
      *vectors[i] = fresh[i];
    }
  }



  template void
  refine_with_transfer<2>(parallel::distributed::Triangulation<2> &,
                          const DoFHandler<2> &,
                          const std::vector<TrilinosWrappers::MPI::Vector *> &,
                          const std::function<void()> &);
  template void
  refine_with_transfer<3>(parallel::distributed::Triangulation<3> &,
                          const DoFHandler<3> &,
                          const std::vector<TrilinosWrappers::MPI::Vector *> &,
                          const std::function<void()> &);
} // namespace sulcus
