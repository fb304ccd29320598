#ifndef sulcus_model_matrix_free_force_h
#define sulcus_model_matrix_free_force_h

#include <deal.II/base/tensor.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Discretisation;
  template <int dim>
  class MaterialPoints;

  /**
   * The internal force R_i = ∫ P(F) : ∇N_i dV of a stress given at the
   * material points, evaluated with deal.II's MatrixFree and FEEvaluation:
   * gradients and their transpose by sum factorisation on the unit cell,
   * the inverse Jacobians and JxW stored once per mesh. What an explicit
   * run evaluates at every step, where no tangent is needed (the residual
   * of the quasi-static solver goes through FEValues with its tangent).
   *
   * Measured against FEValues and against a loop over stored shape
   * gradients in benchmarks/residual_speed (doc/benchmarks.md); the
   * residual agrees with the FEValues one to round-off (unit_model). The
   * state must satisfy the constraints (it is read as it is, hanging
   * values included), the residual goes through them as
   * AffineConstraints::distribute_local_to_global() does.
   */
  template <int dim>
  class MatrixFreeForce
  {
  public:
    /**
     * The law at the @p n points of one cell, MaterialPoints indices
     * @p first to @p first + n − 1, of weights @p JxW: the stresses P(F)
     * into @p P (set, not added), the energies times JxW added where the
     * law keeps its sums; false if an F is not admissible. One call per
     * cell, so that the law's own dispatch is paid per cell.
     */
    using PointLaw = std::function<bool(unsigned int          first,
                                        unsigned int          n,
                                        const Tensor<2, dim> *F,
                                        const double         *JxW,
                                        Tensor<2, dim>       *P)>;

    /** What one pass finds on this rank. */
    struct Sums
    {
      double min_J = 1e300;
      /** Centre of the cell of min_J. */
      Point<dim> min_J_at;
      bool       valid = true;
    };

    MatrixFreeForce();
    ~MatrixFreeForce();

    /** Prepare the owned cells of @p disc (after every mesh change). */
    void
    reinit(const Discretisation<dim> &disc, const MaterialPoints<dim> &points);

    /** Forget the mesh (frees the memory). */
    void
    clear();

    /** Whether reinit() was called since the last clear(). */
    bool
    ready() const;

    /**
     * The force of @p law at the state @p u (owned DoFs) into @p residual
     * (owned DoFs, overwritten). Collective. After an inadmissible point
     * the rank skips its remaining cells (the state is rejected anyway).
     */
    Sums
    apply(const TrilinosWrappers::MPI::Vector &u,
          TrilinosWrappers::MPI::Vector       &residual,
          const PointLaw                      &law);

    /** Bytes per owned cell (for the memory report). */
    std::size_t
    memory_per_cell() const;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace sulcus

#endif
