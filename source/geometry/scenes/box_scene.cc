#include <deal.II/base/function.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/geometry/scene.h>

namespace sulcus
{
  /**
   * `Scene/Type = box`: the unit square or cube for the method of
   * manufactured solutions. Its whole boundary is the outer surface and
   * carries the manufactured displacement: the constraints here make the
   * boundary DoFs given (homogeneous), and the model sets their values.
   */
  template <int dim>
  class BoxScene : public Scene<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &)
    {
    }

    void
    parse_parameters(ParameterHandler &) override
    {
    }

    void
    create_coarse_mesh(parallel::distributed::Triangulation<dim> &tria) override
    {
      GridGenerator::hyper_cube(tria, 0., 1.);
    }

    void
    add_displacement_constraints(
      const DoFHandler<dim>     &dof_handler,
      AffineConstraints<double> &constraints) override
    {
      VectorTools::interpolate_boundary_values(dof_handler,
                                               BoundaryId::outer,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints);
    }

    double
    length_scale() const override
    {
      return 1.;
    }

    bool
    constrains_whole_boundary() const override
    {
      return true;
    }
  };
} // namespace sulcus

SULCUS_REGISTER_SCENE(sulcus::BoxScene,
                      "box",
                      "the unit square or cube, for the method of "
                      "manufactured solutions only (its whole boundary takes "
                      "the manufactured displacement).")
