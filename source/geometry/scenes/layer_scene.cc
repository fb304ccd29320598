#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/scenes/layer_scene.h>
#include <sulcus/geometry/sliding_sides.h>

#include <algorithm>
#include <cmath>

namespace sulcus
{
  template <int dim>
  void
  LayerScene<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Layer");
    prm.declare_entry("Width",
                      "1",
                      Patterns::Double(0.),
                      "Lateral size W of the block (its period if the sides "
                      "are periodic).");
    prm.declare_entry("Depth",
                      "0.5",
                      Patterns::Double(0.),
                      "Depth D of the block (film plus substrate).");
    prm.declare_entry("Lateral boundary",
                      "periodic",
                      Patterns::Selection("periodic|sliding"),
                      "Lateral sides: periodic, or sliding (zero normal "
                      "displacement, free tangential motion). Free "
                      "(traction-free) sides would let the film expand "
                      "without compression, so they are not offered.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  void
  LayerScene<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Layer");
    width    = prm.get_double("Width");
    depth    = prm.get_double("Depth");
    periodic = prm.get("Lateral boundary") == "periodic";
    prm.leave_subsection();
    prm.leave_subsection();
    if (!(width > 0. && depth > 0.))
      throw InputError("Scene/Layer/Depth",
                       "the layer block needs a positive width and depth");
  }



  template <int dim>
  void
  LayerScene<dim>::create_coarse_mesh(
    parallel::distributed::Triangulation<dim> &tria)
  {
    // Cells of aspect ratio close to 1: as many across the width as the
    // width holds depths.
    std::vector<unsigned int> reps(dim, 1);
    Point<dim>                lo, hi;
    for (unsigned int d = 0; d + 1 < dim; ++d)
    {
      reps[d]
        = std::max(1u, static_cast<unsigned int>(std::round(width / depth)));
      lo[d] = -width / 2.;
      hi[d] = width / 2.;
    }
    lo[dim - 1] = -depth;
    hi[dim - 1] = 0.;
    GridGenerator::subdivided_hyper_rectangle(tria, reps, lo, hi, true);
    // colorize: x- 0, x+ 1, y- 2, y+ 3, z- 4, z+ 5.
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
        {
          const unsigned int id = cell->face(f)->boundary_id();
          if (id == 2 * (dim - 1) + 1)
            cell->face(f)->set_boundary_id(BoundaryId::outer);
          else if (id == 2 * (dim - 1))
            cell->face(f)->set_boundary_id(BoundaryId::bottom);
          else
            cell->face(f)->set_boundary_id(BoundaryId::side_first + id);
        }
    if (periodic)
    {
      std::vector<GridTools::PeriodicFacePair<
        typename parallel::distributed::Triangulation<dim>::cell_iterator>>
        pairs;
      for (unsigned int d = 0; d + 1 < dim; ++d)
        GridTools::collect_periodic_faces(tria,
                                          BoundaryId::side_first + 2 * d,
                                          BoundaryId::side_first + 2 * d + 1,
                                          d,
                                          pairs);
      tria.add_periodicity(pairs);
    }
  }



  template <int dim>
  void
  LayerScene<dim>::add_displacement_constraints(
    const DoFHandler<dim>     &dof_handler,
    AffineConstraints<double> &constraints)
  {
    if (periodic)
      for (unsigned int d = 0; d + 1 < dim; ++d)
        DoFTools::make_periodicity_constraints(dof_handler,
                                               BoundaryId::side_first + 2 * d,
                                               BoundaryId::side_first + 2 * d
                                                 + 1,
                                               d,
                                               constraints);
    VectorTools::interpolate_boundary_values(dof_handler,
                                             BoundaryId::bottom,
                                             Functions::ZeroFunction<dim>(dim),
                                             constraints);
    if (!periodic)
      constrain_sliding_sides(dof_handler, constraints);
  }



  template <int dim>
  double
  LayerScene<dim>::length_scale() const
  {
    return depth;
  }



  template <int dim>
  bool
  LayerScene<dim>::has_closed_surface() const
  {
    return false;
  }



  template class LayerScene<2>;
  template class LayerScene<3>;
} // namespace sulcus

SULCUS_REGISTER_SCENE(sulcus::LayerScene,
                      "layer",
                      "a growing film on a substrate block, clamped at the "
                      "bottom (subsection Layer).")
