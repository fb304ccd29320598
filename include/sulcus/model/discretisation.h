#ifndef sulcus_model_discretisation_h
#define sulcus_model_discretisation_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/geometry/surface_distance.h>

#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Scene;

  /**
   * The finite element space of a stage: the p4est mesh, Q_p vector
   * elements with an isoparametric mapping and Gauss quadrature of p + 1
   * points, the DoFs with their index sets, the constraints (hanging nodes
   * and the scene's supports) and the distance to the outer surface of
   * the reference configuration. What every layer above reads; it holds
   * no solution, so that the quasi-static and the explicit integrators
   * own theirs.
   */
  template <int dim>
  class Discretisation
  {
  public:
    Discretisation(MPI_Comm comm, unsigned int degree);
    ~Discretisation();

    /**
     * Distribute the DoFs and build the constraints: hanging nodes plus
     * @p scene's supports; support_dofs lists the owned DoFs the scene
     * constrains (for the support reactions).
     */
    void
    setup_dofs(Scene<dim> &scene);

    /** Recompute the distance to the outer surface of the mesh. */
    void
    update_distance(const Scene<dim> &scene);

    /** @p v on the owned DoFs. */
    void
    reinit_owned(TrilinosWrappers::MPI::Vector &v) const;

    /** @p v on the owned DoFs with the relevant ones as ghosts. */
    void
    reinit_ghosted(TrilinosWrappers::MPI::Vector &v) const;

    MPI_Comm                                  comm;
    const unsigned int                        degree;
    parallel::distributed::Triangulation<dim> triangulation;
    const FESystem<dim>                       fe;
    const MappingQ<dim>                       mapping;
    const QGauss<dim>                         quadrature;
    DoFHandler<dim>                           dof_handler;
    IndexSet                                  owned_dofs;
    IndexSet                                  relevant_dofs;
    AffineConstraints<double>                 constraints;
    /** Owned DoFs constrained by the scene's supports. */
    std::vector<types::global_dof_index> support_dofs;
    /** Distance to the outer surface of the reference configuration. */
    SurfaceDistance<dim> distance;
  };
} // namespace sulcus

#endif
