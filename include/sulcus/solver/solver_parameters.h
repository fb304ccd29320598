#ifndef sulcus_solver_solver_parameters_h
#define sulcus_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace sulcus
{
  using namespace dealii;

  /** Newton–Raphson with backtracking line search (doc/theory.md). */
  struct NewtonParameters
  {
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    unsigned int max_iterations     = 20;
    double       absolute_tolerance = 1e-9;
    double       relative_tolerance = 1e-8;
    bool         line_search        = true;
    unsigned int max_line_search    = 8;
    bool         extrapolate        = true;
    bool         verbose            = false;

    /**
     * How a Newton step is safeguarded. `residual`: backtracking on |R|.
     * `energy`: the problem of each step is the minimisation of the
     * incremental potential Π(u) = E(u) + η/(2Δt) |u - u_n|²_M, so the step
     * must decrease Π (Armijo); a Newton direction that does not descend
     * (an indefinite tangent past the instability) or whose line search
     * fails is replaced by the solution of (K + λM) du = R with λ raised
     * tenfold until it does — a shift that only changes the iteration,
     * never the converged equilibrium. Residual backtracking can converge
     * onto the unstable branch and so delay a snap; energy descent cannot.
     *
     * `kinsol`: SUNDIALS' KINSOL drives the iteration (its line search on
     * ½|R|², its own forcing terms) with this problem's residual, tangent,
     * linear solver and det F check, so that the two Newton codes can be
     * compared on the same equations (doc/benchmarks.md).
     */
    enum class Globalisation
    {
      residual,
      energy,
      kinsol
    };
    Globalisation globalisation = Globalisation::residual;
    /** Raises of λ per Newton iteration before the step is cut. */
    unsigned int max_shifts = 8;
    /**
     * With KINSOL: iterations between rebuilds of the tangent (1: Newton;
     * more: KINSOL's modified Newton, which reuses the factorisation or
     * preconditioner as long as its convergence tests allow).
     */
    unsigned int kinsol_setup_interval = 1;
  };

  /**
   * Adaptive steps in t with cut-back of the quasi-static integrator
   * (subsection "Time integration").
   */
  struct StepParameters
  {
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    double       initial_step  = 0.02;
    double       minimum_step  = 1e-5;
    double       maximum_step  = 0.05;
    double       growth_factor = 1.5;
    unsigned int easy_newton   = 5;
    unsigned int max_cutbacks  = 12;
  };

  /**
   * The damped dynamics of `Time integration/Method = explicit`
   * (subsection "Time integration/Explicit"): ρ ü + ρ γ u̇ = -R(u, t) with
   * a lumped mass, leapfrog steps of a fraction of the stable step, and
   * the cut-back when a step goes wrong (doc/theory.md).
   */
  struct ExplicitParameters
  {
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    /** ρ per reference volume, in units of μ_g t² / L². */
    double density = 0.01;
    /** γ (1 / t): the damping force is ρ γ u̇. */
    double damping = 10.;
    /** The step is this fraction of the stable step 2 / ω_max. */
    double safety_factor = 0.9;
    /** Length in t of one reported step (a row of statistics.csv). */
    double report_interval = 0.01;
    /** The stable step is estimated again after this much t. */
    double estimate_interval = 0.05;
    /** Lanczos iterations of each estimate of ω_max. */
    unsigned int lanczos_iterations = 24;
    /** Consecutive cut-backs of a reported step before the run stops. */
    unsigned int max_cutbacks = 6;
    /**
     * Mass scaling: a cell whose own largest frequency is above that of a
     * cube of this edge gets the density ρ (ω_e / ω_cube)², so that no
     * cell limits the step below what such a cube would; 0 is off.
     */
    double mass_scaling_size = 0.;
    /**
     * Whether the mass scaling follows the deformed cells (re-evaluated
     * after every reported step) or is fixed by the reference mesh.
     */
    bool mass_scaling_deformed = false;
    /**
     * Contact mass scaling: the largest ω² contact pairs may add, over the
     * elastic ω²_max; the pressed nodes are made heavier (0: off).
     */
    double contact_mass_scaling = 0.;
    /** The internal force by MatrixFree (Model::use_matrix_free()). */
    bool matrix_free_force = true;
  };

  /** Inner linear solver of each Newton step. */
  struct LinearSolverParameters
  {
    enum class Type
    {
      automatic,
      direct,
      cg,
      gmres
    };

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    Type         type                  = Type::automatic;
    unsigned int direct_threshold      = 5000;
    double       tolerance             = 1e-3;
    bool         eisenstat_walker      = true;
    unsigned int max_iterations        = 2000;
    double       aggregation_threshold = 1e-4;
    unsigned int smoother_sweeps       = 2;
  };

} // namespace sulcus

#endif
