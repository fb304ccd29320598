#ifndef sulcus_solver_linear_solver_h
#define sulcus_solver_linear_solver_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/solver/solver_parameters.h>

#include <memory>
#include <string>
#include <vector>

class Epetra_MultiVector;

namespace sulcus
{
  using namespace dealii;

  /**
   * The inner solve K du = -R of each Newton step (doc/theory.md): a direct
   * solver (Trilinos Amesos KLU) for small problems, or CG preconditioned
   * by Trilinos ML smoothed-aggregation AMG whose near-null space is the
   * rigid-body modes (3 in 2D, 6 in 3D), with GMRES as fallback when CG
   * fails on a tangent that is indefinite past the instability. deal.II
   * 9.4 cannot build the rigid-body modes itself, so they are computed from
   * the DoF support points here and handed to ML as a pre-computed null
   * space.
   */
  template <int dim>
  class LinearSolver
  {
  public:
    explicit LinearSolver(const LinearSolverParameters &parameters);
    ~LinearSolver();

    /** Compute the rigid-body modes for the current DoFs. */
    void
    setup(const DoFHandler<dim> &dof_handler, const Mapping<dim> &mapping);

    /** What a solve did. */
    struct Result
    {
      unsigned int iterations = 0;
      std::string  method;
    };

    /**
     * Solve @p matrix x = @p rhs to the relative tolerance @p tolerance
     * (ignored by the direct solver). Throws SolverControl::NoConvergence
     * if every method failed. With @p definite the caller wants a solution
     * only if the matrix is positive definite (the energy globalisation
     * shifts it otherwise): CG stops at the first direction of negative
     * curvature it meets and there is no GMRES fallback, so an indefinite
     * tangent costs a few iterations instead of two failed solves.
     */
    Result
    solve(const TrilinosWrappers::SparseMatrix &matrix,
          TrilinosWrappers::MPI::Vector        &x,
          const TrilinosWrappers::MPI::Vector  &rhs,
          double                                tolerance,
          bool                                  definite = false);

    /** Bytes of the preconditioner and its near null space on this rank. */
    std::size_t
    memory_consumption() const;

  private:
    void
    build_preconditioner(const TrilinosWrappers::SparseMatrix &matrix);

    LinearSolverParameters              prm;
    bool                                higher_order = false;
    types::global_dof_index             n_dofs       = 0;
    IndexSet                            owned;
    std::vector<std::vector<double>>    modes;
    std::unique_ptr<Epetra_MultiVector> null_space;
    TrilinosWrappers::PreconditionAMG   amg;
  };
} // namespace sulcus

#endif
