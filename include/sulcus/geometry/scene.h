#ifndef sulcus_geometry_scene_h
#define sulcus_geometry_scene_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <sulcus/geometry/mesh_import.h>
#include <sulcus/physics/cortical_profile.h>

#include <array>
#include <memory>

namespace sulcus
{
  class SurfaceSnap;
  template <int dim>
  class SurfaceDistance;
} // namespace sulcus

#include <set>
#include <string>
#include <utility>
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
    /** The cut face of a half brain: a symmetry (sliding) plane. */
    constexpr types::boundary_id symmetry = 6;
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
      box,
      mesh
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

    Type                 type = Type::ellipsoid;
    std::vector<double>  semi_axes;
    MeshImportParameters import;
    double               layer_width         = 1.;
    double               layer_depth         = 0.5;
    Lateral              lateral             = Lateral::periodic;
    unsigned int         global_refinements  = 3;
    unsigned int         cortex_refinements  = 2;
    double               cortex_depth_factor = 2.;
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
   * - "mesh": a brain read from a file (3D only, see import_mesh()): a free
   *   body held by 3-2-1 point constraints like the ellipsoid, or a half
   *   brain whose cut face slides on the symmetry plane, the remaining
   *   rigid motions (in-plane translations and the rotation about the
   *   plane normal) removed by point constraints on that face. Boundary
   *   vertices created by refinement are moved onto the input surface.
   *
   * A scene models only what it needs: the 2D scenes are plane-strain
   * cross-sections, not thin 3D slabs.
   */
  /**
   * Distances between the meshed outer boundary and the input surface of an
   * imported brain (Scene::distance_to_input).
   */
  struct BoundaryFidelity
  {
    /** Largest and mean distance of a boundary vertex from the input. */
    double boundary_max = 0., boundary_mean = 0.;
    /** Largest and mean distance of an input vertex from the boundary. */
    double input_max = 0., input_mean = 0.;
    /** The boundary vertex and the input vertex farthest off. */
    Point<3> boundary_worst, input_worst;
  };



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

    /**
     * For an imported brain: move the outer boundary vertices onto the
     * input surface where that keeps the cells valid (after refinement; see
     * SurfaceSnap). Nothing for the built-in scenes, whose manifolds place
     * new points exactly.
     */
    void
    fit_to_surface(parallel::distributed::Triangulation<dim> &tria) const;

    /**
     * For an imported brain: the two halves of the Hausdorff distance
     * between the outer boundary @p boundary and the input surface, sampled
     * at vertices, with their means and where the maxima are (so that a
     * distance that does not fall under refinement can be traced to the
     * feature that holds it). Zero for built-in scenes.
     */
    BoundaryFidelity
    distance_to_input(const Triangulation<dim>   &tria,
                      const SurfaceDistance<dim> &boundary) const;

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

    /**
     * For a half brain: true, with the axis and position of its symmetry
     * plane (statistics then mirror the surface to measure the whole brain).
     */
    bool
    symmetry_plane(unsigned int &axis, double &position) const;

    /** What the mesh import did (empty for built-in scenes). */
    const std::vector<std::string> &
    mesh_report() const;

  private:
    void
    create_imported_mesh(parallel::distributed::Triangulation<dim> &tria) const;

    /**
     * The mesh vertex nearest to @p target the first time it is asked for
     * (and again only once that vertex has gone).
     */
    Point<dim>
    pinned_vertex(const DoFHandler<dim> &dof_handler,
                  const Point<dim>      &target) const;

    SceneParameters prm;
    /** Targets of the point constraints and the vertices chosen for them. */
    mutable std::vector<std::pair<Point<dim>, Point<dim>>> pins;
    /** Filled by create_coarse_mesh() for an imported mesh. */
    mutable std::vector<std::string>           report;
    mutable bool                               has_symmetry      = false;
    mutable unsigned int                       symmetry_axis     = 0;
    mutable double                             symmetry_position = 0.;
    mutable double                             imported_length   = 1.;
    mutable Point<dim>                         imported_centre;
    mutable Tensor<1, dim>                     imported_half_extent;
    mutable std::shared_ptr<const SurfaceSnap> snapper;
  };
} // namespace sulcus

#endif
