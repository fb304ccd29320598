#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/error_estimator.h>

#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/refinement/refinement_indicators.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sulcus
{
  template <int dim>
  double
  depth_along(const typename Triangulation<dim>::cell_iterator &cell,
              const Tensor<1, dim>                             &normal)
  {
    double low = std::numeric_limits<double>::max(), high = -low;
    for (const unsigned int v : cell->vertex_indices())
    {
      const double s = normal * cell->vertex(v);
      low            = std::min(low, s);
      high           = std::max(high, s);
    }
    return high - low;
  }



  template <int dim>
  void
  layer_geometry(const Triangulation<dim>   &tria,
                 const SurfaceDistance<dim> &distance,
                 Vector<float>              &nearest,
                 Vector<float>              &depth)
  {
    nearest.reinit(tria.n_active_cells());
    depth.reinit(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        Tensor<1, dim> normal;
        const double   d = distance.distance(cell->center(), &normal);
        // At the surface itself the direction may be undefined (d = 0):
        // then the cell's own extent in its widest direction is used.
        const double extent                = normal.norm() > 0.5
                                               ? depth_along<dim>(cell, normal)
                                               : cell->diameter();
        depth[cell->active_cell_index()]   = extent;
        nearest[cell->active_cell_index()] = std::max(0., d - 0.5 * extent);
      }
  }



  template <int dim>
  double
  min_cells_across(const Triangulation<dim>   &tria,
                   const SurfaceDistance<dim> &distance,
                   const double                h,
                   const double                band)
  {
    Vector<float> nearest, depth;
    layer_geometry(tria, distance, nearest, depth);
    double deepest = 0.;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() && nearest[cell->active_cell_index()] < band)
        deepest = std::max(deepest, double(depth[cell->active_cell_index()]));
    deepest = Utilities::MPI::max(deepest, tria.get_communicator());
    return deepest > 0. ? h / deepest : 0.;
  }



  template <int dim>
  Vector<float>
  elastic_compression(const Mapping<dim>                  &mapping,
                      const DoFHandler<dim>               &dof_handler,
                      const TrilinosWrappers::MPI::Vector &u,
                      const Quadrature<dim>               &quadrature,
                      const MaterialPoints<dim>           &points)
  {
    Vector<float> compression(dof_handler.get_triangulation().n_active_cells());
    FEValues<dim> fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_gradients);
    const FEValuesExtractors::Vector disp(0);
    const unsigned int               nq = quadrature.size();
    std::vector<Tensor<2, dim>>      grads(nq);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        fe_values[disp].get_function_gradients(u, grads);
        double largest = 0.;
        for (unsigned int q = 0; q < nq; ++q)
        {
          const Tensor<2, dim> F = deformation_gradient(grads[q]);
          const Tensor<2, dim> Fe
            = F
              * points.growth(points.index(cell->active_cell_index(), q))
                  .inverse();
          const auto lambda
            = eigenvalues(symmetrize(transpose(Fe) * Fe)); // descending
          const double sigma_min = std::sqrt(std::max(0., lambda[dim - 1]));
          largest                = std::max(largest, 1. - sigma_min);
        }
        compression[cell->active_cell_index()] = std::max(0., largest);
      }
    return compression;
  }



  template <int dim>
  Vector<float>
  kelly_indicator(const Mapping<dim>                  &mapping,
                  const DoFHandler<dim>               &dof_handler,
                  const TrilinosWrappers::MPI::Vector &u,
                  const SurfaceDistance<dim>          &distance,
                  const CorticalProfile               &profile,
                  const double                         h)
  {
    const auto   &tria = dof_handler.get_triangulation();
    Vector<float> estimate(tria.n_active_cells());
    KellyErrorEstimator<dim>::estimate(mapping,
                                       dof_handler,
                                       QGauss<dim - 1>(
                                         dof_handler.get_fe().degree + 1),
                                       {},
                                       u,
                                       estimate,
                                       ComponentMask(),
                                       nullptr,
                                       numbers::invalid_unsigned_int,
                                       tria.locally_owned_subdomain());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const double mu
          = profile.shear_modulus(distance.distance(cell->center()), h);
        estimate[cell->active_cell_index()] *= std::sqrt(mu / profile.mu_gray);
      }
    return estimate;
  }



#define SULCUS_INSTANTIATE(dim)                                               \
  template double depth_along<dim>(const Triangulation<dim>::cell_iterator &, \
                                   const Tensor<1, dim> &);                   \
  template void   layer_geometry<dim>(const Triangulation<dim> &,             \
                                    const SurfaceDistance<dim> &,           \
                                    Vector<float> &,                        \
                                    Vector<float> &);                       \
  template double min_cells_across<dim>(const Triangulation<dim> &,           \
                                        const SurfaceDistance<dim> &,         \
                                        double,                               \
                                        double);                              \
  template Vector<float> elastic_compression<dim>(                            \
    const Mapping<dim> &,                                                     \
    const DoFHandler<dim> &,                                                  \
    const TrilinosWrappers::MPI::Vector &,                                    \
    const Quadrature<dim> &,                                                  \
    const MaterialPoints<dim> &);                                             \
  template Vector<float> kelly_indicator<dim>(                                \
    const Mapping<dim> &,                                                     \
    const DoFHandler<dim> &,                                                  \
    const TrilinosWrappers::MPI::Vector &,                                    \
    const SurfaceDistance<dim> &,                                             \
    const CorticalProfile &,                                                  \
    double);

  SULCUS_INSTANTIATE(2)
  SULCUS_INSTANTIATE(3)
#undef SULCUS_INSTANTIATE
} // namespace sulcus
