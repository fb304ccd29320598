#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <sulcus/geometry/surface_distance.h>
#include <sulcus/model/material_points.h>
#include <sulcus/model/vertex_mask.h>

namespace sulcus
{
  template <int dim>
  void
  MaterialPoints<dim>::reinit(const DoFHandler<dim>      &dof_handler,
                              const Mapping<dim>         &mapping,
                              const Quadrature<dim>      &quadrature,
                              const SurfaceDistance<dim> &distance,
                              const GrowthLaw<dim>       &growth,
                              const VertexMask<dim>      *labels)
  {
    n_q              = quadrature.size();
    const auto &tria = dof_handler.get_triangulation();
    slot.assign(tria.n_active_cells(), numbers::invalid_unsigned_int);
    unsigned int n_owned = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        slot[cell->active_cell_index()] = n_owned++;
    points.assign(std::size_t(n_owned) * n_q, GrowthPoint<dim>());
    points.shrink_to_fit();
    stretches.assign(points.size(), 1.);
    stretches.shrink_to_fit();
    history.clear();
    history.shrink_to_fit();
    FEValues<dim> fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_quadrature_points);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        for (unsigned int q = 0; q < n_q; ++q)
        {
          const Point<dim> &X  = fe_values.quadrature_point(q);
          auto             &gp = points[index(cell->active_cell_index(), q)];
          gp.distance          = distance.distance(X, &gp.normal);
          gp.mask              = growth.mask(X);
          if (labels != nullptr && labels->active())
            gp.mask *= labels->value(X + gp.distance * gp.normal);
          gp.noise = growth.noise(X);
        }
      }
  }



  template <int dim>
  void
  MaterialPoints<dim>::set_time(const GrowthLaw<dim> &growth)
  {
    isotropic = growth.is_isotropic();
    for (std::size_t k = 0; k < points.size(); ++k)
      stretches[k] = growth.stretch(points[k]);
  }



  template <int dim>
  unsigned int
  MaterialPoints<dim>::n_points_per_cell() const
  {
    return n_q;
  }



  template <int dim>
  unsigned int
  MaterialPoints<dim>::n_points() const
  {
    return points.size();
  }



  template <int dim>
  unsigned int
  MaterialPoints<dim>::index(const unsigned int cell,
                             const unsigned int q) const
  {
    Assert(cell < slot.size() && slot[cell] != numbers::invalid_unsigned_int,
           ExcMessage("material points exist at owned cells only"));
    return slot[cell] * n_q + q;
  }



  template <int dim>
  const GrowthPoint<dim> &
  MaterialPoints<dim>::geometry(const unsigned int k) const
  {
    return points[k];
  }



  template <int dim>
  GrowthTensor<dim>
  MaterialPoints<dim>::growth(const unsigned int k) const
  {
    GrowthTensor<dim> G;
    G.stretch   = stretches[k];
    G.normal    = points[k].normal;
    G.isotropic = isotropic;
    return G;
  }



  template <int dim>
  bool
  MaterialPoints<dim>::has_prestrain() const
  {
    return !history.empty();
  }



  template <int dim>
  const Tensor<2, dim> &
  MaterialPoints<dim>::prestrain(const unsigned int k) const
  {
    return history[k];
  }



  template <int dim>
  const std::vector<Tensor<2, dim>> &
  MaterialPoints<dim>::prestrains() const
  {
    return history;
  }



  template <int dim>
  void
  MaterialPoints<dim>::set_prestrain(std::vector<Tensor<2, dim>> values)
  {
    Assert(values.empty() || values.size() == points.size(),
           ExcDimensionMismatch(values.size(), points.size()));
    history = std::move(values);
  }



  template <int dim>
  std::size_t
  MaterialPoints<dim>::memory_consumption() const
  {
    return slot.capacity() * sizeof(unsigned int)
           + points.capacity() * sizeof(GrowthPoint<dim>)
           + stretches.capacity() * sizeof(double)
           + history.capacity() * sizeof(Tensor<2, dim>);
  }



  template <int dim>
  struct HistoryTransfer<dim>::Data
  {
    Data(const DoFHandler<dim> &dof_handler, const unsigned int degree)
        : scalar(degree)
        , fe(scalar, dim * dim)
        , dg(dof_handler.get_triangulation())
    {
    }

    const FE_DGQ<dim>             scalar;
    const FESystem<dim>           fe;
    DoFHandler<dim>               dg;
    Quadrature<dim>               quadrature;
    TrilinosWrappers::MPI::Vector field;
  };



  template <int dim>
  HistoryTransfer<dim>::HistoryTransfer(const DoFHandler<dim>     &dof_handler,
                                        const Quadrature<dim>     &quadrature,
                                        const unsigned int         degree,
                                        const MaterialPoints<dim> &points)
  {
    if (!points.has_prestrain())
      return;
    data             = std::make_unique<Data>(dof_handler, degree);
    data->quadrature = quadrature;
    data->dg.distribute_dofs(data->fe);
    data->field.reinit(data->dg.locally_owned_dofs(),
                       dof_handler.get_communicator());

    const unsigned int n_q = quadrature.size();
    const unsigned int n_s = data->scalar.n_dofs_per_cell();
    FullMatrix<double> projection(n_s, n_q);
    FETools::compute_projection_from_quadrature_points_matrix(data->scalar,
                                                              quadrature,
                                                              quadrature,
                                                              projection);
    Vector<double>                       at_points(n_q), coefficients(n_s);
    std::vector<types::global_dof_index> dofs(data->fe.n_dofs_per_cell());
    for (const auto &cell : data->dg.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int c = 0; c < dim * dim; ++c)
        {
          for (unsigned int q = 0; q < n_q; ++q)
            at_points[q] = points.prestrain(
              points.index(cell->active_cell_index(), q))[c / dim][c % dim];
          projection.vmult(coefficients, at_points);
          for (unsigned int m = 0; m < n_s; ++m)
            data->field(dofs[data->fe.component_to_system_index(c, m)])
              = coefficients[m];
        }
      }
    data->field.compress(VectorOperation::insert);
  }



  template <int dim>
  HistoryTransfer<dim>::HistoryTransfer(const DoFHandler<dim> &dof_handler,
                                        const Quadrature<dim> &quadrature,
                                        const unsigned int     degree)
      : data(std::make_unique<Data>(dof_handler, degree))
  {
    data->quadrature = quadrature;
  }



  template <int dim>
  HistoryTransfer<dim>::~HistoryTransfer() = default;



  template <int dim>
  bool
  HistoryTransfer<dim>::active() const
  {
    return data != nullptr;
  }



  template <int dim>
  const DoFHandler<dim> &
  HistoryTransfer<dim>::field_dof_handler() const
  {
    return data->dg;
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector &
  HistoryTransfer<dim>::field()
  {
    return data->field;
  }



  template <int dim>
  void
  HistoryTransfer<dim>::distribute_dofs()
  {
    if (data)
      data->dg.distribute_dofs(data->fe);
  }



  template <int dim>
  void
  HistoryTransfer<dim>::finish(MaterialPoints<dim> &points) const
  {
    if (!data)
      return;
    const unsigned int n_q = data->quadrature.size();
    const unsigned int n_s = data->scalar.n_dofs_per_cell();
    FullMatrix<double> interpolation(n_q, n_s);
    FETools::compute_interpolation_to_quadrature_points_matrix(data->scalar,
                                                               data->quadrature,
                                                               interpolation);
    Tensor<2, dim> identity;
    for (unsigned int d = 0; d < dim; ++d)
      identity[d][d] = 1.;
    std::vector<Tensor<2, dim>>          values(points.n_points(), identity);
    Vector<double>                       coefficients(n_s), at_points(n_q);
    std::vector<types::global_dof_index> dofs(data->fe.n_dofs_per_cell());
    for (const auto &cell : data->dg.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int c = 0; c < dim * dim; ++c)
        {
          for (unsigned int m = 0; m < n_s; ++m)
            coefficients[m]
              = data->field(dofs[data->fe.component_to_system_index(c, m)]);
          interpolation.vmult(at_points, coefficients);
          for (unsigned int q = 0; q < n_q; ++q)
            values[points.index(cell->active_cell_index(), q)][c / dim][c % dim]
              = at_points[q];
        }
      }
    points.set_prestrain(std::move(values));
  }



  template class MaterialPoints<2>;
  template class MaterialPoints<3>;
  template class HistoryTransfer<2>;
  template class HistoryTransfer<3>;
} // namespace sulcus
