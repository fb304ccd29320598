#ifndef sulcus_geometry_scenes_layer_scene_h
#define sulcus_geometry_scenes_layer_scene_h

#include <sulcus/geometry/scene.h>

namespace sulcus
{
  /**
   * `Scene/Type = layer`: a growing film on a substrate, the verification
   * case of a thin layer's buckling. The block [-W/2, W/2]^(dim-1) × [-D, 0]
   * has its top as the outer surface, is clamped at the bottom, and has
   * periodic or sliding (zero normal displacement) lateral sides. Free
   * sides would let the film expand without compression, so they are not
   * offered.
   */
  template <int dim>
  class LayerScene : public Scene<dim>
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

    bool
    has_closed_surface() const override;

  private:
    double width    = 1.;
    double depth    = 0.5;
    bool   periodic = true;
  };
} // namespace sulcus

#endif
