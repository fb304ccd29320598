#ifndef sulcus_solver_element_frequency_h
#define sulcus_solver_element_frequency_h

#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * The largest natural frequency of one cell on its own, for the mass
   * scaling of the explicit integrator: ω²_e, the top eigenvalue of
   * M_e⁻¹ K_e with K_e the linear elastic stiffness of the reference cell
   * (shear modulus 1, bulk modulus the given ratio) and M_e its row-sum
   * lumped mass of unit density.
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
     * ω²_e of the unit square or cube: a cube of edge a has this over a²,
     * the yardstick of a mass scaling size a.
     */
    double
    unit_cube_omega_square();

  private:
    /** ω²_e from @p fe_values, reinitialised on the cell. */
    double
    from_values(const FEValues<dim> &fe_values);

    const Mapping<dim>       &mapping;
    const FiniteElement<dim> &fe;
    const Quadrature<dim>     quadrature;
    FEValues<dim>             fe_values;
    const double              lambda;
    FullMatrix<double>        stiffness;
    Vector<double>            inverse_sqrt_mass, x, y, z;
  };
} // namespace sulcus

#endif
