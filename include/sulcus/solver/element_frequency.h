#ifndef sulcus_solver_element_frequency_h
#define sulcus_solver_element_frequency_h

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * The largest natural frequency of one cell on its own, for the mass
   * scaling of the explicit integrator: ω²_e, the top eigenvalue of
   * M_e⁻¹ K_e with K_e the linear elastic stiffness of the cell in the
   * reference or in a deformed configuration (shear modulus 1, bulk
   * modulus the given ratio) and M_e its row-sum lumped mass of unit
   * density per reference volume.
   *
   * Why a cell's own eigenvalue and not its shortest edge: the assembled
   * ω²_max of a lumped-mass mesh is at most the largest ω²_e of its cells
   * (the element eigenvalue theorem), and the cells that come close to it
   * are the flat and the skewed ones, whose edges may all be long. The
   * hexahedra of a tetrahedron split have short edges and moderate
   * frequencies; a sheared cell has long edges and a high one. ω²_e sorts
   * them as the step does.
   *
   * ω²_e is found by power iterations on M_e^-1/2 K_e M_e^-1/2 from a
   * vector that alternates in sign from node to node (close to the
   * highest mode of a regular cell); the Rayleigh quotient is a lower
   * bound within a few per cent after the iterations done here. It only
   * decides which cells are made heavier: the stable step itself comes
   * from the global estimate of the integrator.
   */
  template <int dim>
  class ElementFrequency
  {
  public:
    ElementFrequency(const Mapping<dim>       &mapping,
                     const FiniteElement<dim> &fe,
                     const Quadrature<dim>    &quadrature,
                     double                    bulk_ratio);

    /**
     * ω²_e of @p cell (a cell of a mesh with this element; its mesh must
     * live as long as this object, whose FEValues keeps the last cell).
     */
    double
    omega_square(const typename Triangulation<dim>::cell_iterator &cell);

    /**
     * ω²_e of @p cell displaced by @p displacement (its values at the
     * cell's DoFs): the stiffness integrated over the deformed cell,
     * ∫ ε_x(φ_i) : C : ε_x(φ_j) dv with the spatial gradients
     * ∇_x φ = F^-T ∇_X φ, against the mass of the reference cell (the mass
     * does not change as the body deforms). A body grown stress-free has
     * exactly this tangent (its intermediate configuration is the deformed
     * one), and a cell squashed in a crease has the frequency its new
     * thickness gives it; the stress stiffness and the stretch dependence
     * of the moduli are left out, as the global estimate takes them into
     * account. A cell inverted at a quadrature point gets its reference
     * value.
     */
    double
    omega_square(const typename Triangulation<dim>::cell_iterator &cell,
                 const Vector<double> &displacement);

    /**
     * ω²_e of the unit square or cube: a cube of edge a has this over a²,
     * the yardstick of a mass scaling size a.
     */
    double
    unit_cube_omega_square();

  private:
    /**
     * ω²_e from @p fe_values, reinitialised on the cell, in the
     * configuration displaced by @p displacement (none: the reference).
     */
    double
    from_values(const FEValues<dim>  &fe_values,
                const Vector<double> *displacement = nullptr);

    const Mapping<dim>       &mapping;
    const FiniteElement<dim> &fe;
    const Quadrature<dim>     quadrature;
    FEValues<dim>             fe_values;
    const double              lambda;
    FullMatrix<double>        stiffness;
    Vector<double>            inverse_sqrt_mass, x, y, z;
    /** The gradients of the shape functions at one quadrature point. */
    std::vector<Tensor<1, dim>> gradients;
    /** F^-T and det F at the quadrature points of the cell. */
    std::vector<Tensor<2, dim>> inverse_transpose;
    std::vector<double>         det;
  };
} // namespace sulcus

#endif
