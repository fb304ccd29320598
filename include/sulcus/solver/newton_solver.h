#ifndef sulcus_solver_newton_solver_h
#define sulcus_solver_newton_solver_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/model/model.h>
#include <sulcus/solver/linear_solver.h>
#include <sulcus/solver/solver_parameters.h>

#include <memory>
#include <string>

namespace sulcus
{
  template <int dim>
  class Discretisation;

  /** What one Newton solve did. */
  struct NewtonResult
  {
    bool         converged         = false;
    unsigned int iterations        = 0;
    unsigned int linear_iterations = 0;
    std::string  failure;
    /** The state reached (valid if converged). */
    Assembly state;
  };

  /**
   * Newton's method for R(u) = 0 of one step, on the residual and
   * tangent of a Model, with one of three globalisations
   * (NewtonParameters::Globalisation): backtracking on |R|, descent of the
   * incremental potential with a shifted tangent (K + λM) where K is
   * indefinite, or SUNDIALS KINSOL on the same equations. Owns the tangent,
   * the residual and the linear solver.
   */
  template <int dim>
  class NewtonSolver
  {
  public:
    NewtonSolver(const NewtonParameters       &newton,
                 const LinearSolverParameters &linear,
                 const Discretisation<dim>    &discretisation,
                 Model<dim>                   &model,
                 TimerOutput                  &timer,
                 const ConditionalOStream     &pcout);
    ~NewtonSolver();

    /**
     * The DoFs changed: sparsity pattern, matrices and vectors, and the
     * rigid-body modes of the AMG.
     */
    void
    reinit();

    /**
     * Set the scale of the absolute residual tolerance: |R| is converged
     * below absolute tolerance × @p scale (μ_g L^(dim-1)).
     */
    void
    set_residual_scale(double scale);

    /**
     * The shift λ of the energy globalisation, which is carried from step
     * to step, to @p record ("newton.shift"); the rest is rebuilt by
     * reinit().
     */
    void
    save_state(CheckpointRecord &record) const;

    void
    load_state(const CheckpointRecord &record);

    /** Bytes of the tangent, the work vectors and the linear solver. */
    std::size_t
    memory_consumption() const;

    /** Assemble at @p u (residual, and the tangent if @p with_matrix). */
    Assembly
    assemble(const TrilinosWrappers::MPI::Vector &u, bool with_matrix);

    /**
     * Solve from @p u, at which @p start was just assembled with the
     * tangent; on return @p u is the last accepted iterate.
     */
    NewtonResult
    solve(TrilinosWrappers::MPI::Vector &u, const Assembly &start);

  private:
    /**
     * One update of the energy globalisation from the state @p a at @p u:
     * solve with the tangent shifted by λM where needed, accept the first
     * update that keeps det F > 0 and decreases the incremental
     * potential. On return @p a is the accepted state, with its tangent.
     * Returns an empty string or why no update was found.
     */
    std::string
    energy_update(TrilinosWrappers::MPI::Vector &u,
                  Assembly                      &a,
                  double                         forcing,
                  NewtonResult                  &result);

    /**
     * Verbose trace of a failed energy update: along the last update d,
     * central differences of Π and R over a range of steps ε against R·d
     * and K d. Errors that fall as ε² say that R and K are the derivatives
     * of Π; a plateau or a jump says which is not (an inconsistent term, a
     * kink of the energy at @p u). Leaves the tangent and residual
     * assembled at @p u.
     */
    void
    report_derivatives(const TrilinosWrappers::MPI::Vector &u);

    /** One residual-backtracking update; empty string or why not. */
    std::string
    residual_update(TrilinosWrappers::MPI::Vector &u,
                    Assembly                      &a,
                    double                         forcing,
                    double                         tolerance,
                    unsigned int                   iteration,
                    NewtonResult                  &result);

    /**
     * The solve by SUNDIALS KINSOL from @p u: KINSOL calls assemble() for
     * residuals and tangents and the linear solver for its systems; a state
     * with det F <= 0 is a recoverable failure, on which KINSOL shortens
     * its step. Converged when |R| <= @p tolerance in the same 2-norm as
     * the other globalisations.
     */
    NewtonResult
    kinsol_solve(TrilinosWrappers::MPI::Vector &u,
                 const Assembly                &start,
                 double                         tolerance);

    NewtonParameters                   prm;
    LinearSolverParameters             linear_prm;
    const Discretisation<dim>         &disc;
    Model<dim>                        &model;
    TimerOutput                       &timer;
    const ConditionalOStream          &pcout;
    TrilinosWrappers::SparseMatrix     tangent;
    TrilinosWrappers::MPI::Vector      residual;
    TrilinosWrappers::MPI::Vector      update;
    TrilinosWrappers::MPI::Vector      trial;
    std::unique_ptr<LinearSolver<dim>> linear_solver;
    double                             residual_scale = 1.;
    /** Current shift λ of the energy globalisation (kept across steps). */
    double shift = 0.;
    /** Smallest nonzero λ: 1e-4 of the ratio of mean diagonals of K, M. */
    double minimum_shift = 0.;
    /** Sum of the diagonal of the mass matrix M of the shift. */
    double mass_diagonal = 0.;
    /**
     * The last energy update, for the verbose trace: the step length taken
     * and the trials refused as inadmissible (det F <= 0, a crossing).
     */
    double       accepted_alpha  = 0.;
    unsigned int refused_trials  = 0;
    unsigned int crossing_trials = 0;
  };
} // namespace sulcus

#endif
