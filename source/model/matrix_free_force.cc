#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/material_points.h>
#include <sulcus/model/matrix_free_force.h>

#include <algorithm>

namespace sulcus
{
  template <int dim>
  struct MatrixFreeForce<dim>::Data
  {
    using VectorType = LinearAlgebra::distributed::Vector<double>;

    MatrixFree<dim, double> matrix_free;
    VectorType              src, dst;
    /** MaterialPoints index of the first point of each lane of a batch. */
    std::vector<unsigned int> first_point;
    unsigned int              degree  = 1;
    unsigned int              n_cells = 0;
    /** The law and the sums of the pass under way. */
    const PointLaw *law = nullptr;
    Sums            sums;
    /** Per point of a cell: F, JxW, P; and P of the batch. */
    std::vector<Tensor<2, dim>>                          F, P;
    std::vector<double>                                  JxW;
    std::vector<Tensor<2, dim, VectorizedArray<double>>> stress;

    /**
     * The cells of @p range: ∇u by sum factorisation, the law lane by
     * lane (the batch holds one cell unless deal.II was built with SIMD),
     * then the transpose. A degree of −1 takes it at run time.
     */
    template <int degree, int n_q_1d>
    void
    local_apply(const MatrixFree<dim, double>               &mf,
                VectorType                                  &out,
                const VectorType                            &in,
                const std::pair<unsigned int, unsigned int> &range)
    {
      FEEvaluation<dim, degree, n_q_1d, dim, double> phi(mf);
      constexpr unsigned int lanes = VectorizedArray<double>::size();
      const unsigned int     n_q   = phi.n_q_points;
      F.resize(n_q);
      P.resize(n_q);
      JxW.resize(n_q);
      stress.resize(n_q);
      for (unsigned int b = range.first; b < range.second && sums.valid; ++b)
      {
        phi.reinit(b);
        // The state satisfies the constraints: read it as it is.
        phi.read_dof_values_plain(in);
        phi.evaluate(EvaluationFlags::gradients);
        const unsigned int active = mf.n_active_entries_per_cell_batch(b);
        for (unsigned int v = 0; v < active; ++v)
        {
          for (unsigned int q = 0; q < n_q; ++q)
          {
            const auto grad = phi.get_gradient(q);
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                F[q][i][j] = grad[i][j][v] + (i == j ? 1. : 0.);
            JxW[q]         = phi.JxW(q)[v];
            const double J = determinant(F[q]);
            if (J < sums.min_J)
            {
              sums.min_J    = J;
              sums.min_J_at = mf.get_cell_iterator(b, v)->center();
            }
          }
          if (!(*law)(first_point[b * lanes + v],
                      n_q,
                      F.data(),
                      JxW.data(),
                      P.data()))
            sums.valid = false;
          for (unsigned int q = 0; q < n_q; ++q)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                stress[q][i][j][v] = P[q][i][j];
        }
        for (unsigned int q = 0; q < n_q; ++q)
        {
          for (unsigned int v = active; v < lanes; ++v)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                stress[q][i][j][v] = 0.;
          phi.submit_gradient(stress[q], q);
        }
        phi.integrate_scatter(EvaluationFlags::gradients, out);
      }
    }
  };



  template <int dim>
  MatrixFreeForce<dim>::MatrixFreeForce() = default;



  template <int dim>
  MatrixFreeForce<dim>::~MatrixFreeForce() = default;



  template <int dim>
  void
  MatrixFreeForce<dim>::reinit(const Discretisation<dim> &disc,
                               const MaterialPoints<dim> &points)
  {
    data         = std::make_unique<Data>();
    data->degree = disc.degree;
    typename MatrixFree<dim, double>::AdditionalData additional;
    additional.tasks_parallel_scheme
      = MatrixFree<dim, double>::AdditionalData::none;
    additional.mapping_update_flags = update_gradients | update_JxW_values;
    data->matrix_free.reinit(disc.mapping,
                             disc.dof_handler,
                             disc.constraints,
                             QGauss<1>(disc.degree + 1),
                             additional);
    data->matrix_free.initialize_dof_vector(data->src);
    data->matrix_free.initialize_dof_vector(data->dst);
    AssertThrow(data->src.locally_owned_size() == disc.owned_dofs.n_elements(),
                ExcInternalError());
    // FEEvaluation's points are the tensor-product points of QGauss<dim>,
    // in the same order.
    const MatrixFree<dim, double> &mf    = data->matrix_free;
    constexpr unsigned int         lanes = VectorizedArray<double>::size();
    data->first_point.assign(mf.n_cell_batches() * lanes, 0);
    for (unsigned int b = 0; b < mf.n_cell_batches(); ++b)
      for (unsigned int v = 0; v < mf.n_active_entries_per_cell_batch(b); ++v)
        data->first_point[b * lanes + v]
          = points.index(mf.get_cell_iterator(b, v)->active_cell_index(), 0);
    data->n_cells = disc.triangulation.n_locally_owned_active_cells();
  }



  template <int dim>
  void
  MatrixFreeForce<dim>::clear()
  {
    data.reset();
  }



  template <int dim>
  bool
  MatrixFreeForce<dim>::ready() const
  {
    return data != nullptr;
  }



  template <int dim>
  typename MatrixFreeForce<dim>::Sums
  MatrixFreeForce<dim>::apply(const TrilinosWrappers::MPI::Vector &u,
                              TrilinosWrappers::MPI::Vector       &residual,
                              const PointLaw                      &law)
  {
    Assert(!u.has_ghost_elements() && !residual.has_ghost_elements(),
           ExcInternalError());
    // The owned DoFs of a p4est mesh are one contiguous range in both.
    std::copy(u.begin(), u.end(), data->src.begin());
    data->law  = &law;
    data->sums = Sums();
    auto &mf   = data->matrix_free;
    if (data->degree == 1)
      mf.cell_loop(&Data::template local_apply<1, 2>,
                   data.get(),
                   data->dst,
                   data->src,
                   true);
    else if (data->degree == 2)
      mf.cell_loop(&Data::template local_apply<2, 3>,
                   data.get(),
                   data->dst,
                   data->src,
                   true);
    else
      mf.cell_loop(&Data::template local_apply<-1, 0>,
                   data.get(),
                   data->dst,
                   data->src,
                   true);
    std::copy(data->dst.begin(), data->dst.end(), residual.begin());
    return data->sums;
  }



  template <int dim>
  std::size_t
  MatrixFreeForce<dim>::memory_per_cell() const
  {
    if (data == nullptr || data->n_cells == 0)
      return 0;
    return (data->matrix_free.memory_consumption()
            + data->src.memory_consumption() + data->dst.memory_consumption()
            + data->first_point.capacity() * sizeof(unsigned int))
           / data->n_cells;
  }



  template class MatrixFreeForce<2>;
  template class MatrixFreeForce<3>;
} // namespace sulcus
