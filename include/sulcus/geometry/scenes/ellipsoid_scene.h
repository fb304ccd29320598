#ifndef sulcus_geometry_scenes_ellipsoid_scene_h
#define sulcus_geometry_scenes_ellipsoid_scene_h

#include <sulcus/geometry/point_supports.h>
#include <sulcus/geometry/scene.h>

#include <vector>

namespace sulcus
{
  /**
   * `Scene/Type = ellipsoid`: a free ellipse (2D, plane strain) or
   * ellipsoid (3D) with the given semi-axes, a disk or ball when they are
   * equal. Its whole boundary is the outer surface, placed exactly on the
   * ellipsoid by EllipsoidManifold under refinement. Rigid-body motion is
   * removed by the statically determinate 3-2-1 (2D: 2-1) point supports
   * at the centre and at points half a semi-axis away along x and y.
   */
  template <int dim>
  class EllipsoidScene : public Scene<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm) override;

    void
    create_coarse_mesh(
      parallel::distributed::Triangulation<dim> &tria) override;

    void
    add_displacement_constraints(
      const DoFHandler<dim>     &dof_handler,
      AffineConstraints<double> &constraints) override;

    double
    length_scale() const override;

  private:
    std::vector<double> semi_axes;
    PointSupports<dim>  supports;
  };
} // namespace sulcus

#endif
