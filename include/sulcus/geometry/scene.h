#ifndef sulcus_geometry_scene_h
#define sulcus_geometry_scene_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <sulcus/base/plugins.h>
#include <sulcus/geometry/boundary_ids.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class SurfaceDistance;
  template <int dim>
  struct Placement;

  /** The mirror plane x_axis = position of a half brain. */
  struct SymmetryPlane
  {
    unsigned int axis     = 0;
    double       position = 0.;
  };

  /**
   * The geometry of a run and its boundary conditions, as ASPECT's
   * GeometryModel::Interface: the coarse mesh with its manifolds and
   * boundary ids, a length scale, the supports that remove rigid-body
   * motion or hold the body, and what the statistics need to know of the
   * outer surface. Each scene is one class in geometry/scenes/, registered
   * with SULCUS_REGISTER_SCENE under the name that `Scene/Type` selects,
   * declaring and parsing its own subsection `Scene/<Name>`.
   *
   * The outer (growing) surface has BoundaryId::outer. A scene models only
   * what it needs: the 2D scenes are plane-strain cross-sections, not thin
   * 3D slabs.
   */
  template <int dim>
  class Scene
  {
  public:
    virtual ~Scene() = default;

    /**
     * Declare `Scene/Type` and every registered scene's subsection (for all
     * dimensions).
     */
    static void
    declare_parameters(ParameterHandler &prm);

    /** The scene that `Scene/Type` names, its parameters parsed. */
    static std::unique_ptr<Scene<dim>>
    create(ParameterHandler &prm);

    /**
     * Read the scene's own parameters; @p prm is at the top level. An
     * InputError names the entry if a value does not fit (for example an
     * ellipsoid with the wrong number of semi-axes for the dimension).
     */
    virtual void
    parse_parameters(ParameterHandler &prm)
      = 0;

    /** Build the coarse mesh with manifolds and boundary ids. */
    virtual void
    create_coarse_mesh(parallel::distributed::Triangulation<dim> &tria)
      = 0;

    /**
     * After refinement: move new outer boundary vertices where the scene's
     * true surface is, if its manifolds do not already place them there
     * (an imported brain snaps them onto the input surface).
     */
    virtual void
    fit_to_surface(parallel::distributed::Triangulation<dim> &tria);

    /**
     * Right after create_coarse_mesh(): move the coarse mesh and the
     * scene's true surface by @p placement (a stage placed onto the
     * previous one's result, doc/architecture.md "Stages"). Only an
     * imported brain can be moved; the built-in scenes hold their shape in
     * manifolds about fixed centres, and the parameters refuse to place
     * them.
     */
    virtual void
    place(parallel::distributed::Triangulation<dim> &tria,
          const Placement<dim>                      &placement);

    /**
     * Lines that say what building the mesh did (the import report, the
     * fit of refined boundaries), printed as "mesh import: ..."; the
     * distances between the meshed boundary @p boundary and the scene's
     * true surface where they can differ.
     */
    virtual std::vector<std::string>
    mesh_report(const Triangulation<dim>   &tria,
                const SurfaceDistance<dim> &boundary) const;

    /**
     * Check the files the scene reads without building anything
     * (`sulcus --validate`); returns report lines.
     */
    virtual std::vector<std::string>
    validate_files(MPI_Comm comm) const;

    /** What an error in the mesh should name (a file, or "Scene"). */
    virtual std::string
    mesh_source() const;

    /**
     * Where a point of the scene's input file is in the stage's mesh (the
     * import's normalisation, then the placement), for data given at the
     * file's vertices; after create_coarse_mesh() and place(). Empty for a
     * scene without an input file (the built-in ones).
     */
    virtual std::function<Point<dim>(const Point<dim> &)>
    from_input_file() const;

    /**
     * Add the scene's displacement constraints (periodicity, a clamped
     * bottom, sliding sides or symmetry plane, rigid-body point supports)
     * to @p constraints, which already holds the hanging-node constraints.
     * Not const: point supports remember the vertices they chose.
     */
    virtual void
    add_displacement_constraints(const DoFHandler<dim>     &dof_handler,
                                 AffineConstraints<double> &constraints)
      = 0;

    /** A length scale of the scene (its largest semi-axis or its depth). */
    virtual double
    length_scale() const = 0;

    /** False for the open top surface of a layer block. */
    virtual bool
    has_closed_surface() const;

    /**
     * Whether the whole boundary is given a displacement (the box of the
     * manufactured solutions), so that only a prescribed solution can
     * drive it.
     */
    virtual bool
    constrains_whole_boundary() const;

    /**
     * A half brain's symmetry plane (statistics then mirror the surface to
     * measure the whole brain); none by default.
     */
    virtual std::optional<SymmetryPlane>
    symmetry_plane() const;

    /** Boundary ids that form the outer (growing) surface. */
    std::set<types::boundary_id>
    outer_surface_ids() const;
  };
} // namespace sulcus

/**
 * Register the scene class template @p Class as `Scene/Type = name`; its
 * subsection is its own business (declared by Class::declare_parameters).
 */
#define SULCUS_REGISTER_SCENE(Class, name, description) \
  SULCUS_REGISTER_PLUGIN(::sulcus::Scene, Class, name, description, 0)

#endif
