#ifndef sulcus_geometry_scenes_imported_brain_scene_h
#define sulcus_geometry_scenes_imported_brain_scene_h

#include <sulcus/geometry/mesh_import.h>
#include <sulcus/geometry/point_supports.h>
#include <sulcus/geometry/registration.h>
#include <sulcus/geometry/scene.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sulcus
{
  class SurfaceSnap;

  /**
   * `Scene/Type = mesh`: a brain read from a file (3D only; see
   * import_mesh() for the formats, checks and meshing), with the
   * parameters of subsection Scene/Mesh. A free body held by 3-2-1 point
   * supports like the ellipsoid (at the mesh vertices nearest to the
   * centre of the bounding box and to points half a semi-extent away along
   * x and y), or a half brain whose cut face slides on the symmetry plane
   * (zero normal displacement), the remaining rigid motions (the two
   * in-plane translations and the rotation about the plane normal) removed
   * at the vertices nearest to the face's centre and to a point beside it.
   * Boundary vertices created by refinement are moved onto the input
   * surface (SurfaceSnap).
   */
  template <int dim>
  class ImportedBrainScene : public Scene<dim>
  {
  public:
    ImportedBrainScene();
    ~ImportedBrainScene() override;

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm) override;

    void
    create_coarse_mesh(
      parallel::distributed::Triangulation<dim> &tria) override;

    void
    fit_to_surface(parallel::distributed::Triangulation<dim> &tria) override;

    /**
     * The import report, the fit of each refinement and the two halves of
     * the Hausdorff distance between the outer boundary @p boundary and
     * the input surface, sampled at vertices, with their means and where
     * the maxima are (so that a distance that does not fall under
     * refinement can be traced to the feature that holds it).
     */
    void
    place(parallel::distributed::Triangulation<dim> &tria,
          const Placement<dim>                      &placement) override;

    std::vector<std::string>
    mesh_report(const Triangulation<dim>   &tria,
                const SurfaceDistance<dim> &boundary) const override;

    std::vector<std::string>
    validate_files(MPI_Comm comm) const override;

    std::string
    mesh_source() const override;

    std::function<Point<dim>(const Point<dim> &)>
    from_input_file() const override;

    void
    add_displacement_constraints(
      const DoFHandler<dim>     &dof_handler,
      AffineConstraints<double> &constraints) override;

    double
    length_scale() const override;

    std::optional<SymmetryPlane>
    symmetry_plane() const override;

  private:
    /** The centre and half extent of the bounding box of @p tria. */
    void
    measure_box(const Triangulation<dim> &tria);

    MeshImportParameters         import;
    std::vector<std::string>     report;
    std::optional<SymmetryPlane> plane;
    Point<dim>                   centre;
    Tensor<1, dim>               half_extent;
    std::shared_ptr<SurfaceSnap> snapper;
    /** From the input file's coordinates to the mesh's. */
    Placement<dim>     file_to_mesh;
    PointSupports<dim> supports;
  };
} // namespace sulcus

#endif
