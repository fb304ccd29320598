#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/ellipsoid_manifold.h>
#include <sulcus/geometry/scenes/ellipsoid_scene.h>

#include <algorithm>

namespace sulcus
{
  template <int dim>
  void
  EllipsoidScene<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Ellipsoid");
    prm.declare_entry("Semi-axes",
                      "1, 1",
                      Patterns::List(Patterns::Double(0.), 2, 3),
                      "Semi-axes of the ellipse or ellipsoid, one per "
                      "dimension.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  void
  EllipsoidScene<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Ellipsoid");
    semi_axes = Utilities::string_to_double(
      Utilities::split_string_list(prm.get("Semi-axes")));
    prm.leave_subsection();
    prm.leave_subsection();
    if (semi_axes.size() != dim)
      throw InputError("Scene/Ellipsoid/Semi-axes",
                       std::to_string(semi_axes.size())
                         + " semi-axes given, but Dimension = "
                         + std::to_string(dim) + " needs "
                         + std::to_string(dim));
    for (const double a : semi_axes)
      if (!(a > 0.))
        throw InputError("Scene/Ellipsoid/Semi-axes",
                         "semi-axes must be positive");
    prm.enter_subsection("Mesh refinement");
    const unsigned int global = prm.get_integer("Global refinements");
    prm.leave_subsection();
    if (global == 0)
      throw InputError("Mesh refinement/Global refinements",
                       "the ellipsoid needs at least 1 global refinement "
                       "(its centre becomes a mesh vertex, where the "
                       "rigid-body constraint sits)");
    supports.set_length_scale(length_scale());
  }



  template <int dim>
  void
  EllipsoidScene<dim>::create_coarse_mesh(
    parallel::distributed::Triangulation<dim> &tria)
  {
    Tensor<1, dim> axes;
    for (unsigned int d = 0; d < dim; ++d)
      axes[d] = semi_axes[d];
    GridGenerator::hyper_ball(tria, Point<dim>(), 1.);
    tria.reset_all_manifolds();
    GridTools::transform(
      [&axes](const Point<dim> &p)
      {
        Point<dim> q;
        for (unsigned int d = 0; d < dim; ++d)
          q[d] = p[d] * axes[d];
        return q;
      },
      tria);
    tria.set_all_manifold_ids(1);
    tria.set_all_manifold_ids_on_boundary(0);
    tria.set_manifold(0, EllipsoidManifold<dim>(axes));
    TransfiniteInterpolationManifold<dim> interior;
    interior.initialize(tria);
    tria.set_manifold(1, interior);
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          cell->face(f)->set_boundary_id(BoundaryId::outer);
  }



  template <int dim>
  void
  EllipsoidScene<dim>::add_displacement_constraints(
    const DoFHandler<dim>     &dof_handler,
    AffineConstraints<double> &constraints)
  {
    Point<dim> b, c;
    b[0] = 0.5 * semi_axes[0];
    c[1] = 0.5 * semi_axes[1];
    supports.fix(dof_handler,
                 Point<dim>(),
                 dim == 2 ? std::vector<unsigned int>{0, 1}
                          : std::vector<unsigned int>{0, 1, 2},
                 constraints);
    supports.fix(dof_handler,
                 b,
                 dim == 2 ? std::vector<unsigned int>{1}
                          : std::vector<unsigned int>{1, 2},
                 constraints);
    if (dim == 3)
      supports.fix(dof_handler, c, {dim - 1}, constraints);
  }



  template <int dim>
  double
  EllipsoidScene<dim>::length_scale() const
  {
    return *std::max_element(semi_axes.begin(), semi_axes.end());
  }



  template class EllipsoidScene<2>;
  template class EllipsoidScene<3>;
} // namespace sulcus

SULCUS_REGISTER_SCENE(sulcus::EllipsoidScene,
                      "ellipsoid",
                      "a free ellipse (2D, plane strain) or ellipsoid (3D); "
                      "a disk or ball if the semi-axes are equal "
                      "(subsection Ellipsoid).")
