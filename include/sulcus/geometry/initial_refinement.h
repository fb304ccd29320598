#ifndef sulcus_geometry_initial_refinement_h
#define sulcus_geometry_initial_refinement_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Scene;

  /**
   * How the coarse mesh of a scene is refined before growth starts
   * (subsection "Mesh refinement"): uniformly, then near the outer surface
   * so that the cortex of thickness h(0) is resolved.
   */
  struct InitialRefinement
  {
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    unsigned int global_refinements = 3;
    unsigned int cortex_refinements = 2;
    /** Cells within this many h(0) (plus their diameter) are refined. */
    double cortex_depth_factor = 2.;

    /**
     * Global refinement, then extra refinement of the cells within
     * (factor × @p h0 + cell diameter) of the outer surface; the scene
     * fits new boundary vertices to its surface after every step.
     */
    template <int dim>
    void
    apply(parallel::distributed::Triangulation<dim> &tria,
          Scene<dim>                                &scene,
          double                                     h0) const;
  };
} // namespace sulcus

#endif
