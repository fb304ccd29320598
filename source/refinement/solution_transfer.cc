#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>

#include <sulcus/refinement/solution_transfer.h>

#include <memory>

namespace sulcus
{
  template <int dim>
  void
  refine_with_transfer(parallel::distributed::Triangulation<dim>  &tria,
                       const std::vector<TransferredVectors<dim>> &fields,
                       const std::function<void()>                &rebuild)
  {
    using Vector        = TrilinosWrappers::MPI::Vector;
    using Transfer      = parallel::distributed::SolutionTransfer<dim, Vector>;
    const MPI_Comm comm = tria.get_communicator();

    // The transfer reads values of ghost cells: it needs ghosted inputs.
    std::vector<std::vector<Vector>>       ghosted(fields.size());
    std::vector<std::unique_ptr<Transfer>> transfers;
    for (unsigned int f = 0; f < fields.size(); ++f)
    {
      const DoFHandler<dim> &dofs = *fields[f].dof_handler;
      IndexSet               relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      std::vector<const Vector *> inputs;
      ghosted[f].resize(fields[f].vectors.size());
      for (unsigned int i = 0; i < fields[f].vectors.size(); ++i)
      {
        ghosted[f][i].reinit(dofs.locally_owned_dofs(), relevant, comm);
        ghosted[f][i] = *fields[f].vectors[i];
        inputs.push_back(&ghosted[f][i]);
      }
      transfers.push_back(std::make_unique<Transfer>(dofs));
      transfers.back()->prepare_for_coarsening_and_refinement(inputs);
    }
    tria.execute_coarsening_and_refinement();
    rebuild();

    for (unsigned int f = 0; f < fields.size(); ++f)
    {
      const auto           &vectors = fields[f].vectors;
      std::vector<Vector>   fresh(vectors.size());
      std::vector<Vector *> outputs;
      for (auto &v : fresh)
      {
        v.reinit(fields[f].dof_handler->locally_owned_dofs(), comm);
        outputs.push_back(&v);
      }
      transfers[f]->interpolate(outputs);
      for (unsigned int i = 0; i < vectors.size(); ++i)
      {
        vectors[i]->reinit(fresh[i]);
        *vectors[i] = fresh[i];
      }
    }
  }



  template void
  refine_with_transfer<2>(parallel::distributed::Triangulation<2> &,
                          const std::vector<TransferredVectors<2>> &,
                          const std::function<void()> &);
  template void
  refine_with_transfer<3>(parallel::distributed::Triangulation<3> &,
                          const std::vector<TransferredVectors<3>> &,
                          const std::function<void()> &);
} // namespace sulcus
