#ifndef sulcus_geometry_sliding_sides_h
#define sulcus_geometry_sliding_sides_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/geometry/boundary_ids.h>

namespace sulcus
{
  /**
   * Hold the normal displacement of the lateral sides of a box-shaped
   * domain (boundary ids BoundaryId::side_first + 2 d + {0, 1} for the
   * directions d < dim − 1): they slide, as in a channel or in one period
   * of a periodic layer.
   */
  template <int dim>
  void
  constrain_sliding_sides(const dealii::DoFHandler<dim>     &dof_handler,
                          dealii::AffineConstraints<double> &constraints)
  {
    for (unsigned int d = 0; d + 1 < dim; ++d)
    {
      const dealii::FEValuesExtractors::Scalar normal(d);
      for (const unsigned int side : {0u, 1u})
        dealii::VectorTools::interpolate_boundary_values(
          dof_handler,
          BoundaryId::side_first + 2 * d + side,
          dealii::Functions::ZeroFunction<dim>(dim),
          constraints,
          dof_handler.get_fe().component_mask(normal));
    }
  }
} // namespace sulcus

#endif
