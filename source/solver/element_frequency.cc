#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/grid/grid_generator.h>

#include <sulcus/solver/element_frequency.h>

#include <cmath>

namespace sulcus
{
  namespace
  {
    /** Power iterations: enough for a few per cent on the cells here. */
    constexpr unsigned int power_iterations = 30;
  } // namespace



  template <int dim>
  ElementFrequency<dim>::ElementFrequency(const Mapping<dim>       &mapping,
                                          const FiniteElement<dim> &fe,
                                          const Quadrature<dim>    &quadrature,
                                          const double              bulk_ratio)
      : mapping(mapping)
      , fe(fe)
      , quadrature(quadrature)
      , fe_values(mapping,
                  fe,
                  quadrature,
                  update_values | update_gradients | update_JxW_values)
      , lambda(bulk_ratio - 2. / 3.)
      , stiffness(fe.n_dofs_per_cell(), fe.n_dofs_per_cell())
      , inverse_sqrt_mass(fe.n_dofs_per_cell())
      , x(fe.n_dofs_per_cell())
      , y(fe.n_dofs_per_cell())
      , z(fe.n_dofs_per_cell())
      , gradients(fe.n_dofs_per_cell())
  {
  }



  template <int dim>
  double
  ElementFrequency<dim>::omega_square(
    const typename Triangulation<dim>::cell_iterator &cell)
  {
    fe_values.reinit(cell);
    return from_values(fe_values);
  }



  template <int dim>
  double
  ElementFrequency<dim>::omega_square(
    const typename Triangulation<dim>::cell_iterator &cell,
    const Vector<double>                             &displacement)
  {
    fe_values.reinit(cell);
    return from_values(fe_values, &displacement);
  }



  template <int dim>
  double
  ElementFrequency<dim>::unit_cube_omega_square()
  {
    // Its own FEValues: the member one keeps the cells of the mesh it
    // was last used on, and this cube does not outlive the call.
    Triangulation<dim> cube;
    GridGenerator::hyper_cube(cube, 0., 1.);
    FEValues<dim> values(mapping, fe, quadrature, fe_values.get_update_flags());
    values.reinit(cube.begin_active());
    return from_values(values);
  }



  template <int dim>
  double
  ElementFrequency<dim>::from_values(const FEValues<dim>  &fe_values,
                                     const Vector<double> *displacement)
  {
    const unsigned int n = fe.n_dofs_per_cell();
    // F at each quadrature point first: a cell inverted anywhere keeps its
    // reference stiffness everywhere, not a mixture.
    const Tensor<2, dim> identity = unit_symmetric_tensor<dim>();
    inverse_transpose.assign(fe_values.n_quadrature_points, identity);
    det.assign(fe_values.n_quadrature_points, 1.);
    if (displacement != nullptr)
      for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
      {
        Tensor<2, dim> F = identity;
        for (unsigned int i = 0; i < n; ++i)
          F[fe.system_to_component_index(i).first]
            += (*displacement)(i)*fe_values.shape_grad(i, q);
        det[q] = determinant(F);
        if (!(det[q] > 0.))
          return from_values(fe_values);
        inverse_transpose[q] = transpose(invert(F));
      }
    stiffness         = 0.;
    inverse_sqrt_mass = 0.;
    for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
    {
      // The mass of the reference cell, the stiffness of the deformed one.
      const double dX = fe_values.JxW(q);
      const double dx = det[q] * dX;
      for (unsigned int i = 0; i < n; ++i)
      {
        gradients[i] = inverse_transpose[q] * fe_values.shape_grad(i, q);
        inverse_sqrt_mass(i) += fe_values.shape_value(i, q) * dX;
      }
      for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int ci = fe.system_to_component_index(i).first;
        const auto        &gi = gradients[i];
        for (unsigned int j = 0; j < n; ++j)
        {
          const unsigned int cj = fe.system_to_component_index(j).first;
          const auto        &gj = gradients[j];
          // λ div φ_i div φ_j + 2μ ε(φ_i) : ε(φ_j) for φ_i = N_i e_ci.
          double k = lambda * gi[ci] * gj[cj] + gi[cj] * gj[ci];
          if (ci == cj)
            k += gi * gj;
          stiffness(i, j) += k * dx;
        }
      }
    }
    for (unsigned int i = 0; i < n; ++i)
      inverse_sqrt_mass(i)
        = inverse_sqrt_mass(i) > 0. ? 1. / std::sqrt(inverse_sqrt_mass(i)) : 0.;
    // Alternating signs by node: near the highest mode of a regular cell,
    // and never orthogonal to it on a distorted one in practice.
    for (unsigned int i = 0; i < n; ++i)
    {
      const auto [c, node] = fe.system_to_component_index(i);
      x(i)                 = ((node + c) % 2 == 0 ? 1. : -1.) * (1. + 0.01 * i);
    }
    double rayleigh = 0.;
    for (unsigned int k = 0; k < power_iterations; ++k)
    {
      x /= x.l2_norm();
      for (unsigned int i = 0; i < n; ++i)
        y(i) = inverse_sqrt_mass(i) * x(i);
      stiffness.vmult(z, y);
      for (unsigned int i = 0; i < n; ++i)
        z(i) *= inverse_sqrt_mass(i);
      rayleigh = x * z;
      x.swap(z);
    }
    return rayleigh;
  }



  template class ElementFrequency<2>;
  template class ElementFrequency<3>;
} // namespace sulcus
