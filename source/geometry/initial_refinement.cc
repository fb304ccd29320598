#include <sulcus/geometry/initial_refinement.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/surface_distance.h>

namespace sulcus
{
  void
  InitialRefinement::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    prm.declare_entry("Global refinements",
                      "3",
                      Patterns::Integer(0, 12),
                      "Uniform refinements of the coarse mesh.");
    prm.declare_entry("Cortex refinements",
                      "2",
                      Patterns::Integer(0, 12),
                      "Further refinements of the cells near the outer "
                      "surface, after the uniform ones.");
    prm.declare_entry("Cortex refinement depth",
                      "2",
                      Patterns::Double(0.),
                      "Cells closer to the outer surface than this many "
                      "initial thicknesses h(0) (plus their diameter) are "
                      "refined by the cortex refinements.");
    prm.leave_subsection();
  }



  void
  InitialRefinement::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    global_refinements  = prm.get_integer("Global refinements");
    cortex_refinements  = prm.get_integer("Cortex refinements");
    cortex_depth_factor = prm.get_double("Cortex refinement depth");
    prm.leave_subsection();
  }



  template <int dim>
  void
  InitialRefinement::apply(parallel::distributed::Triangulation<dim> &tria,
                           Scene<dim>                                &scene,
                           const double                               h0) const
  {
    for (unsigned int r = 0; r < global_refinements; ++r)
    {
      tria.refine_global(1);
      scene.fit_to_surface(tria);
    }
    const double depth = cortex_depth_factor * h0;
    for (unsigned int r = 0; r < cortex_refinements; ++r)
    {
      SurfaceDistance<dim> distance;
      distance.reinit(tria, scene.outer_surface_ids());
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned()
            && distance.distance(cell->center()) < depth + cell->diameter())
          cell->set_refine_flag();
      tria.execute_coarsening_and_refinement();
      scene.fit_to_surface(tria);
    }
  }



  template void
  InitialRefinement::apply(parallel::distributed::Triangulation<2> &,
                           Scene<2> &,
                           double) const;
  template void
  InitialRefinement::apply(parallel::distributed::Triangulation<3> &,
                           Scene<3> &,
                           double) const;
} // namespace sulcus
