#ifndef sulcus_output_checkpoint_mesh_h
#define sulcus_output_checkpoint_mesh_h

#include <deal.II/distributed/tria.h>

#include <sulcus/refinement/solution_transfer.h>

#include <functional>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Write the p4est mesh @p tria with the (non-ghosted) vectors of
   * @p fields to the files @p filename, filename.info and the attached
   * data files, collectively over the mesh's communicator. The positions
   * of the vertices of every owned cell are attached too: p4est keeps
   * only the refinement tree, and the boundary vertices of a refined mesh
   * were moved onto the scene's surface in a way that depends on the
   * order of the refinements (vertices held back to keep their cells
   * valid), which rebuilding the tree does not reproduce.
   */
  template <int dim>
  void
  save_mesh_with_fields(parallel::distributed::Triangulation<dim>  &tria,
                        const std::vector<TransferredVectors<dim>> &fields,
                        const std::string                          &filename);

  /**
   * Read what save_mesh_with_fields() wrote into @p tria, which must hold
   * the same coarse mesh and nothing else: the refinement tree, then the
   * vertex positions (owned cells from the file, ghost cells from their
   * owners), then @p rebuild (which must distribute the DoFs of every
   * DoFHandler in @p fields), then the vectors, on the new locally owned
   * index sets. The number of ranks may differ from the run that wrote it.
   */
  template <int dim>
  void
  load_mesh_with_fields(parallel::distributed::Triangulation<dim>  &tria,
                        const std::vector<TransferredVectors<dim>> &fields,
                        const std::string                          &filename,
                        const std::function<void()>                &rebuild);
} // namespace sulcus

#endif
