#ifndef sulcus_geometry_scene_h
#define sulcus_geometry_scene_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <sulcus/physics/cortical_profile.h>

#include <set>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /** Boundary ids used by all scenes. */
  namespace BoundaryId
  {
    /** The outer (growing) surface: the brain's pial surface. */
    constexpr types::boundary_id outer = 0;
    /** The bottom of a layer-on-substrate block. */
    constexpr types::boundary_id bottom = 1;
    /** Lateral sides of a block: x-, x+, y-, y+ are 2, 3, 4, 5. */
    constexpr types::boundary_id side_first = 2;
  } // namespace BoundaryId

  /**
   * The parameters of the built-in scenes. Dimension independent, so that
   * they can be read before the dimension is known.
   */
  struct SceneParameters
  {
    enum class Type
    {
      ellipsoid,
      layer,
      box
    };
    enum class Lateral
    {
      periodic,
      sliding
    };

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm, unsigned int dim);

    Type                type = Type::ellipsoid;
    std::vector<double> semi_axes;
    double              layer_width         = 1.;
    double              layer_depth         = 0.5;
    Lateral             lateral             = Lateral::periodic;
    unsigned int        global_refinements  = 3;
    unsigned int        cortex_refinements  = 2;
    double              cortex_depth_factor = 2.;
  };

  /**
   * A built-in geometry with its boundary conditions (DESIGN.md §1,
   * "Scene"):
   *
   * - "ellipsoid": a free body, the ellipse (2D, plane strain) or
   *   ellipsoid (3D) with the given semi-axes; a disk or ball when they are
   *   equal. Its boundary is the outer surface; rigid-body motion is
   *   removed by the statically determinate 3-2-1 (2D: 2-1) point
   *   constraints, which react with zero force to the self-equilibrated
   *   growth load.
   * - "layer": a block [-W/2, W/2]^(dim-1) × [-D, 0] whose top is the
   *   outer surface, clamped at the bottom, with periodic or sliding
   *   (zero normal displacement) lateral sides. This is the verification
   *   case of a growing film on a substrate.
   *
   * A scene models only what it needs: the 2D scenes are plane-strain
   * cross-sections, not thin 3D slabs.
   */
  template <int dim>
  class Scene
  {
  public:
    explicit Scene(const SceneParameters &parameters);

    /** Coarse mesh with manifolds and boundary ids. */
    void
    create_coarse_mesh(parallel::distributed::Triangulation<dim> &tria) const;

    /**
     * Global refinement, then extra refinement of the cells within
     * (factor × h(0) + cell diameter) of the outer surface.
     */
    void
    refine_initial_mesh(parallel::distributed::Triangulation<dim> &tria,
                        const CorticalProfile &profile) const;

    /** Boundary ids that form the outer (growing) surface. */
    std::set<types::boundary_id>
    outer_surface_ids() const;

    /**
     * Add the scene's displacement constraints (periodicity, clamped
     * bottom, sliding sides, rigid-body point constraints) to
     * @p constraints, which already holds the hanging-node constraints.
     */
    void
    add_displacement_constraints(const DoFHandler<dim>     &dof_handler,
                                 AffineConstraints<double> &constraints) const;

    /** A length scale of the scene (the largest semi-axis or the depth). */
    double
    length_scale() const;

    /** False for the open top surface of the layer block. */
    bool
    has_closed_surface() const;

    const SceneParameters &
    parameters() const;

  private:
    SceneParameters prm;
  };
} // namespace sulcus

#endif
