#include <deal.II/base/mpi.h>

#include <sulcus/geometry/point_supports.h>

#include <algorithm>
#include <limits>

namespace sulcus
{
  namespace
  {
    /**
     * The mesh vertex closest to @p target, the same on every rank: each
     * rank proposes its closest locally owned vertex, the closest wins (ties
     * go to the lowest rank, whose point is then broadcast).
     */
    template <int dim>
    Point<dim>
    nearest_vertex(const DoFHandler<dim> &dof_handler, const Point<dim> &target)
    {
      double     best = std::numeric_limits<double>::max();
      Point<dim> best_point;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            if (cell->vertex(v).distance(target) < best)
            {
              best       = cell->vertex(v).distance(target);
              best_point = cell->vertex(v);
            }
      const MPI_Comm comm = dof_handler.get_communicator();
      const auto     all  = Utilities::MPI::all_gather(comm, best);
      unsigned int   root = 0;
      for (unsigned int r = 1; r < all.size(); ++r)
        if (all[r] < all[root])
          root = r;
      return Utilities::MPI::broadcast(comm, best_point, root);
    }
  } // namespace



  template <int dim>
  PointSupports<dim>::PointSupports(const double length_scale)
      : length(length_scale)
  {
  }



  template <int dim>
  void
  PointSupports<dim>::set_length_scale(const double length_scale)
  {
    length = length_scale;
  }



  template <int dim>
  Point<dim>
  PointSupports<dim>::pinned_vertex(const DoFHandler<dim> &dof_handler,
                                    const Point<dim>      &target)
  {
    const double tolerance = 1e-12 * length;
    auto         pin       = std::find_if(pins.begin(),
                            pins.end(),
                            [&](const auto &p)
                            { return p.first.distance(target) <= tolerance; });
    if (pin == pins.end())
      pin = pins.insert(pins.end(),
                        {target, nearest_vertex(dof_handler, target)});
    else if (nearest_vertex(dof_handler, pin->second).distance(pin->second)
             > tolerance)
      pin->second = nearest_vertex(dof_handler, target);
    return pin->second;
  }



  template <int dim>
  void
  PointSupports<dim>::fix(const DoFHandler<dim>           &dof_handler,
                          const Point<dim>                &target,
                          const std::vector<unsigned int> &components,
                          AffineConstraints<double>       &constraints)
  {
    const Point<dim> p         = pinned_vertex(dof_handler, target);
    const double     tolerance = 1e-10 * length;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned int v : cell->vertex_indices())
          if (cell->vertex(v).distance(p) < tolerance)
            for (const unsigned int c : components)
            {
              const auto dof = cell->vertex_dof_index(v, c);
              if (!constraints.is_constrained(dof))
                constraints.add_line(dof);
            }
  }



  template class PointSupports<2>;
  template class PointSupports<3>;
} // namespace sulcus
