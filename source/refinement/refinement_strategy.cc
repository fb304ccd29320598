#include <deal.II/base/mpi.h>
#include <deal.II/distributed/grid_refinement.h>

#include <sulcus/refinement/refinement_strategy.h>

namespace sulcus
{
  template <int dim>
  RefinementStrategy<dim>::RefinementStrategy(
    const RefinementParameters &parameters,
    const unsigned int          minimum_level)
      : prm(parameters)
      , min_level(minimum_level)
  {
  }



  template <int dim>
  typename RefinementStrategy<dim>::Demand
  RefinementStrategy<dim>::layer_demand(const Triangulation<dim> &tria,
                                        const Vector<float>      &nearest,
                                        const Vector<float>      &depth,
                                        const double              h) const
  {
    Demand       demand(tria.n_active_cells(), 0);
    const double band   = prm.layer_depth * h;
    const double wanted = h / prm.cells_across;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const unsigned int c = cell->active_cell_index();
        if (nearest[c] < band)
          // A little slack so that a cell of exactly the wanted depth
          // (round-off of the projection) is left alone.
          demand[c] = depth[c] > wanted * (1. + 1e-6) ? 1
                      : 2. * depth[c] <= wanted       ? -1
                                                      : 0;
        else
          // The parent reaches about one more depth towards the surface.
          demand[c] = nearest[c] - depth[c] >= band ? -1 : 0;
      }
    return demand;
  }



  template <int dim>
  typename RefinementStrategy<dim>::Demand
  RefinementStrategy<dim>::compression_demand(const Triangulation<dim> &tria,
                                              const Vector<float> &compression,
                                              const Vector<float> &nearest,
                                              const double         h) const
  {
    double sum = 0., count = 0.;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned()
          && nearest[cell->active_cell_index()] < prm.layer_depth * h)
      {
        sum += compression[cell->active_cell_index()];
        count += 1.;
      }
    const MPI_Comm comm = tria.get_communicator();
    count               = Utilities::MPI::sum(count, comm);
    const double mean
      = count > 0. ? Utilities::MPI::sum(sum, comm) / count : 0.;

    Demand       demand(tria.n_active_cells(), 0);
    const double excess = prm.compression_excess;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const double c = compression[cell->active_cell_index()] - mean;
        demand[cell->active_cell_index()] = c > excess         ? 1
                                            : c < 0.5 * excess ? -1
                                                               : 0;
      }
    return demand;
  }



  template <int dim>
  typename RefinementStrategy<dim>::Demand
  RefinementStrategy<dim>::estimate_demand(
    parallel::distributed::Triangulation<dim> &tria,
    const Vector<float>                       &estimate) const
  {
    // deal.II chooses the global thresholds and sets the flags; they are
    // read back as demands and cleared, so that mark() decides alone.
    for (const auto &cell : tria.active_cell_iterators())
      cell->clear_refine_flag(), cell->clear_coarsen_flag();
    parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
      tria, estimate, prm.refine_fraction, prm.coarsen_fraction);
    Demand demand(tria.n_active_cells(), 0);
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        auto &d = demand[cell->active_cell_index()];
        d = cell->refine_flag_set() ? 1 : cell->coarsen_flag_set() ? -1 : 0;
        cell->clear_refine_flag();
        cell->clear_coarsen_flag();
      }
    return demand;
  }



  template <int dim>
  unsigned long long
  RefinementStrategy<dim>::mark(parallel::distributed::Triangulation<dim> &tria,
                                const std::vector<Demand> &demands,
                                const Veto                &may_refine,
                                const Veto                &may_coarsen) const
  {
    unsigned long long flagged = 0;
    for (const auto &cell : tria.active_cell_iterators())
    {
      cell->clear_refine_flag();
      cell->clear_coarsen_flag();
      if (!cell->is_locally_owned() || demands.empty())
        continue;
      const unsigned int c       = cell->active_cell_index();
      bool               refine  = false;
      bool               coarsen = true;
      for (const auto &d : demands)
      {
        refine |= d[c] > 0;
        coarsen &= d[c] < 0;
      }
      const unsigned int level = cell->level();
      if (refine && level < prm.maximum_level)
        cell->set_refine_flag();
      else if (!refine && coarsen && level > min_level)
        cell->set_coarsen_flag();
    }
    // Counted after smoothing, which drops coarsening flags unless all
    // siblings carry one: a non-zero count means the mesh will change.
    tria.prepare_coarsening_and_refinement();
    if (may_refine || may_coarsen)
      for (unsigned int pass = 0; pass < 4; ++pass)
      {
        bool dropped = false;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
          {
            if (may_refine && cell->refine_flag_set() && !may_refine(cell))
            {
              cell->clear_refine_flag();
              dropped = true;
            }
            // A family is judged once, by its first child.
            if (may_coarsen && cell->coarsen_flag_set() && cell->level() > 0
                && cell->parent()->child(0) == cell
                && !may_coarsen(cell->parent()))
            {
              for (unsigned int c = 0; c < cell->parent()->n_children(); ++c)
                cell->parent()->child(c)->clear_coarsen_flag();
              dropped = true;
            }
          }
        if (!Utilities::MPI::logical_or(dropped, tria.get_communicator()))
          break;
        tria.prepare_coarsening_and_refinement();
      }
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned()
          && (cell->refine_flag_set() || cell->coarsen_flag_set()))
        ++flagged;
    return Utilities::MPI::sum(flagged, tria.get_communicator());
  }



  template class RefinementStrategy<2>;
  template class RefinementStrategy<3>;
} // namespace sulcus
