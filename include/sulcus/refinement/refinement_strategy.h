#ifndef sulcus_refinement_refinement_strategy_h
#define sulcus_refinement_refinement_strategy_h

#include <deal.II/distributed/tria.h>
#include <deal.II/lac/vector.h>

#include <sulcus/refinement/refinement_parameters.h>

#include <functional>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Turns the criteria of RefinementParameters into refine and coarsen
   * flags. Each criterion states, per owned active cell, a demand: refine
   * (+1), keep (0) or may coarsen (-1). A cell is refined if any selected
   * criterion demands it and coarsened only if every selected criterion
   * allows it, always within the minimum and maximum levels. This keeps
   * the criteria independent (a cell resolved for the layer is never
   * coarsened because Kelly finds its error small) and makes adding one a
   * local change.
   */
  template <int dim>
  class RefinementStrategy
  {
  public:
    /** Per active cell index: -1 may coarsen, 0 keep, +1 refine. */
    using Demand = std::vector<signed char>;

    RefinementStrategy(const RefinementParameters &parameters,
                       unsigned int                minimum_level);

    /**
     * The layer criterion for thickness @p h from layer_geometry(): refine
     * a cell within layer_depth·h of the surface that is deeper than
     * h / cells_across; allow coarsening where its parent would still
     * satisfy the criterion or lie outside the band.
     */
    Demand
    layer_demand(const Triangulation<dim> &tria,
                 const Vector<float>      &nearest,
                 const Vector<float>      &depth,
                 double                    h) const;

    /**
     * The sulcus criterion from elastic_compression() and the layer
     * geometry: a cell is refined where its compression exceeds the mean
     * over the cells of the layer band (within layer_depth·h of the
     * surface, over all ranks) by more than the threshold, and may be
     * coarsened below half of that excess. Before folding the compressed
     * layer is uniform and nothing is marked; a forming sulcus
     * concentrates compression long before the surface creases.
     */
    Demand
    compression_demand(const Triangulation<dim> &tria,
                       const Vector<float>      &compression,
                       const Vector<float>      &nearest,
                       double                    h) const;

    /**
     * The fixed-fraction criterion on an error estimate (thresholds chosen
     * over all ranks, as by parallel::distributed::GridRefinement).
     */
    Demand
    estimate_demand(parallel::distributed::Triangulation<dim> &tria,
                    const Vector<float>                       &estimate) const;

    /**
     * Whether a cell may really be refined (called with an active cell) or
     * a family coarsened (called with the parent).
     */
    using Veto
      = std::function<bool(const typename Triangulation<dim>::cell_iterator &)>;

    /**
     * Set the flags from @p demands (see the class documentation) and let
     * the triangulation smooth them. A refinement flag that @p may_refine
     * refuses, or the coarsening flags of a family whose parent
     * @p may_coarsen refuses, are dropped again (also flags that smoothing
     * added) and the smoothing repeated. Returns the number of cells flagged
     * for refinement plus those flagged for coarsening, over all ranks.
     */
    unsigned long long
    mark(parallel::distributed::Triangulation<dim> &tria,
         const std::vector<Demand>                 &demands,
         const Veto                                &may_refine  = Veto(),
         const Veto                                &may_coarsen = Veto()) const;

  private:
    RefinementParameters prm;
    unsigned int         min_level;
  };
} // namespace sulcus

#endif
