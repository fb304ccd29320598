#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>

#include <sulcus/refinement/solution_transfer.h>

#include <memory>

namespace sulcus
{
  template <int dim>
  std::vector<TrilinosWrappers::MPI::Vector>
  ghosted_copies(const TransferredVectors<dim> &field)
  {
    const DoFHandler<dim> &dofs = *field.dof_handler;
    IndexSet               relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    std::vector<TrilinosWrappers::MPI::Vector> copies(field.vectors.size());
    for (unsigned int i = 0; i < field.vectors.size(); ++i)
    {
      copies[i].reinit(dofs.locally_owned_dofs(),
                       relevant,
                       dofs.get_communicator());
      copies[i] = *field.vectors[i];
    }
    return copies;
  }



  template <int dim>
  void
  refill(
    const TransferredVectors<dim> &field,
    const std::function<void(std::vector<TrilinosWrappers::MPI::Vector *> &)>
      &fill)
  {
    const DoFHandler<dim>                       &dofs = *field.dof_handler;
    std::vector<TrilinosWrappers::MPI::Vector>   fresh(field.vectors.size());
    std::vector<TrilinosWrappers::MPI::Vector *> outputs;
    for (auto &v : fresh)
    {
      v.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
      outputs.push_back(&v);
    }
    fill(outputs);
    for (unsigned int i = 0; i < field.vectors.size(); ++i)
    {
      field.vectors[i]->reinit(fresh[i]);
      *field.vectors[i] = fresh[i];
    }
  }



  template <int dim>
  void
  refine_with_transfer(parallel::distributed::Triangulation<dim>  &tria,
                       const std::vector<TransferredVectors<dim>> &fields,
                       const std::function<void()>                &rebuild)
  {
    using Vector   = TrilinosWrappers::MPI::Vector;
    using Transfer = parallel::distributed::SolutionTransfer<dim, Vector>;
    // The transfer reads values of ghost cells: it needs ghosted inputs.
    std::vector<std::vector<Vector>>       ghosted;
    std::vector<std::unique_ptr<Transfer>> transfers;
    for (const auto &field : fields)
    {
      ghosted.push_back(ghosted_copies(field));
      std::vector<const Vector *> inputs;
      for (const auto &v : ghosted.back())
        inputs.push_back(&v);
      transfers.push_back(std::make_unique<Transfer>(*field.dof_handler));
      transfers.back()->prepare_for_coarsening_and_refinement(inputs);
    }
    tria.execute_coarsening_and_refinement();
    rebuild();
    for (unsigned int f = 0; f < fields.size(); ++f)
      refill(fields[f],
             [&](std::vector<Vector *> &outputs)
             { transfers[f]->interpolate(outputs); });
  }



  template void
  refine_with_transfer<2>(parallel::distributed::Triangulation<2> &,
                          const std::vector<TransferredVectors<2>> &,
                          const std::function<void()> &);
  template void
  refine_with_transfer<3>(parallel::distributed::Triangulation<3> &,
                          const std::vector<TransferredVectors<3>> &,
                          const std::function<void()> &);
  template std::vector<TrilinosWrappers::MPI::Vector>
  ghosted_copies<2>(const TransferredVectors<2> &);
  template std::vector<TrilinosWrappers::MPI::Vector>
  ghosted_copies<3>(const TransferredVectors<3> &);
  template void
  refill<2>(
    const TransferredVectors<2> &,
    const std::function<void(std::vector<TrilinosWrappers::MPI::Vector *> &)>
      &);
  template void
  refill<3>(
    const TransferredVectors<3> &,
    const std::function<void(std::vector<TrilinosWrappers::MPI::Vector *> &)>
      &);
} // namespace sulcus
