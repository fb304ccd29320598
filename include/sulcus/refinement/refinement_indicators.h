#ifndef sulcus_refinement_refinement_indicators_h
#define sulcus_refinement_refinement_indicators_h

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <sulcus/geometry/surface_distance.h>
#include <sulcus/model/material_points.h>
#include <sulcus/physics/cortical_profile.h>

#include <set>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * Extent of a cell along the unit normal @p normal: the spread of its
   * vertices projected on it. Near the surface this is the cell's share of
   * the cortical thickness, whatever the cell's shape or orientation.
   */
  template <int dim>
  double
  depth_along(const typename Triangulation<dim>::cell_iterator &cell,
              const Tensor<1, dim>                             &normal);

  /**
   * The per-cell quantities the layer criterion needs, indexed by active
   * cell index (zero on cells not owned): the distance of the cell's
   * nearest part to the outer surface (centre distance minus half the
   * depth, at least 0) and its depth along the surface normal.
   */
  template <int dim>
  void
  layer_geometry(const Triangulation<dim>   &tria,
                 const SurfaceDistance<dim> &distance,
                 Vector<float>              &nearest,
                 Vector<float>              &depth);

  /**
   * The fewest cells across the thickness @p h among the owned cells
   * within @p band of the outer surface (h over the largest depth there),
   * reduced over all ranks: what "N cells through the cortex" measures.
   */
  template <int dim>
  double
  min_cells_across(const Triangulation<dim>   &tria,
                   const SurfaceDistance<dim> &distance,
                   double                      h,
                   double                      band);

  /**
   * Largest elastic compression 1 - σ_min(F G⁻¹) over the quadrature
   * points of each owned cell (σ_min the smallest singular value of the
   * elastic part of the deformation), from the ghosted displacement
   * @p u and the growth tensors of the material points @p points (at the
   * points of @p quadrature). 0 where the layer is stretched.
   */
  template <int dim>
  Vector<float>
  elastic_compression(const Mapping<dim>                  &mapping,
                      const DoFHandler<dim>               &dof_handler,
                      const TrilinosWrappers::MPI::Vector &u,
                      const Quadrature<dim>               &quadrature,
                      const MaterialPoints<dim>           &points);

  /**
   * Kelly's estimate of the error of @p u (ghosted) in the energy norm: the
   * jump of the displacement gradient across faces, times √(μ/μ_g) at the
   * cell centre so that a soft region counts by its share of the energy.
   */
  template <int dim>
  Vector<float>
  kelly_indicator(const Mapping<dim>                  &mapping,
                  const DoFHandler<dim>               &dof_handler,
                  const TrilinosWrappers::MPI::Vector &u,
                  const SurfaceDistance<dim>          &distance,
                  const CorticalProfile               &profile,
                  double                               h);
} // namespace sulcus

#endif
