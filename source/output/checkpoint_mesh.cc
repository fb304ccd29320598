#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/grid/grid_tools.h>

#include <sulcus/output/checkpoint_mesh.h>

#include <cstring>
#include <memory>

namespace sulcus
{
  namespace
  {
    using MPIVector = TrilinosWrappers::MPI::Vector;

    template <int dim>
    using Transfer = parallel::distributed::SolutionTransfer<dim, MPIVector>;

    /** Bytes of the vertex positions of one cell (fixed size). */
    template <int dim>
    constexpr std::size_t                     vertex_bytes
      = GeometryInfo<dim>::vertices_per_cell *dim * sizeof(double);
  } // namespace



  template <int dim>
  void
  save_mesh_with_fields(parallel::distributed::Triangulation<dim>  &tria,
                        const std::vector<TransferredVectors<dim>> &fields,
                        const std::string                          &filename)
  {
    using Cell = typename Triangulation<dim>::cell_iterator;
    tria.register_data_attach(
      [](const Cell &cell, const auto)
      {
        std::vector<char> bytes(vertex_bytes<dim>);
        char             *out = bytes.data();
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int c = 0; c < dim; ++c, out += sizeof(double))
          {
            const double x = cell->vertex(v)[c];
            std::memcpy(out, &x, sizeof(double));
          }
        return bytes;
      },
      /*returns_variable_size_data=*/false);

    // The transfer reads the values of every DoF of an owned cell.
    std::vector<std::vector<MPIVector>>         ghosted;
    std::vector<std::unique_ptr<Transfer<dim>>> transfers;
    for (const auto &field : fields)
    {
      ghosted.push_back(ghosted_copies(field));
      std::vector<const MPIVector *> inputs;
      for (const auto &v : ghosted.back())
        inputs.push_back(&v);
      transfers.push_back(std::make_unique<Transfer<dim>>(*field.dof_handler));
      transfers.back()->prepare_for_serialization(inputs);
    }
    tria.save(filename);
  }



  template <int dim>
  void
  load_mesh_with_fields(parallel::distributed::Triangulation<dim>  &tria,
                        const std::vector<TransferredVectors<dim>> &fields,
                        const std::string                          &filename,
                        const std::function<void()>                &rebuild)
  {
    using Cell = typename Triangulation<dim>::cell_iterator;
    tria.load(filename);
    // The handles follow the order of registration in
    // save_mesh_with_fields(): the vertices first.
    const unsigned int handle
      = tria.register_data_attach([](const Cell &, const auto)
                                  { return std::vector<char>(); },
                                  /*returns_variable_size_data=*/false);
    std::vector<bool> moved(tria.n_vertices(), false);
    tria.notify_ready_to_unpack(
      handle,
      [&moved](const Cell &cell, const auto, const auto &range)
      {
        AssertThrow(static_cast<std::size_t>(range.end() - range.begin())
                      == vertex_bytes<dim>,
                    ExcMessage("checkpoint: wrong size of a cell's vertices"));
        const char *in = &*range.begin();
        for (const unsigned int v : cell->vertex_indices())
        {
          for (unsigned int c = 0; c < dim; ++c, in += sizeof(double))
            std::memcpy(&cell->vertex(v)[c], in, sizeof(double));
          moved[cell->vertex_index(v)] = true;
        }
      });
    // Vertices of ghost cells that no owned cell shares come from the
    // ranks that own them.
    const std::vector<bool> owned = GridTools::get_locally_owned_vertices(tria);
    for (unsigned int v = 0; v < moved.size(); ++v)
      moved[v] = moved[v] && owned[v];
    tria.communicate_locally_moved_vertices(moved);

    rebuild();
    for (const auto &field : fields)
    {
      Transfer<dim> transfer(*field.dof_handler);
      refill(field,
             [&transfer](std::vector<MPIVector *> &outputs)
             { transfer.deserialize(outputs); });
    }
  }



  template void
  save_mesh_with_fields<2>(parallel::distributed::Triangulation<2> &,
                           const std::vector<TransferredVectors<2>> &,
                           const std::string &);
  template void
  save_mesh_with_fields<3>(parallel::distributed::Triangulation<3> &,
                           const std::vector<TransferredVectors<3>> &,
                           const std::string &);
  template void
  load_mesh_with_fields<2>(parallel::distributed::Triangulation<2> &,
                           const std::vector<TransferredVectors<2>> &,
                           const std::string &,
                           const std::function<void()> &);
  template void
  load_mesh_with_fields<3>(parallel::distributed::Triangulation<3> &,
                           const std::vector<TransferredVectors<3>> &,
                           const std::string &,
                           const std::function<void()> &);
} // namespace sulcus
