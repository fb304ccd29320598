#include <sulcus/base/input_error.h>
#include <sulcus/solver/solver_parameters.h>

namespace sulcus
{
  void
  NewtonParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Newton");
    prm.declare_entry("Max iterations",
                      "20",
                      Patterns::Integer(1, 1000),
                      "Newton iterations per step before the step is cut "
                      "(with the energy globalisation up to twice as many "
                      "while |R| still falls tenfold per iteration).");
    prm.declare_entry("Absolute residual tolerance",
                      "1e-9",
                      Patterns::Double(0.),
                      "Converged when |R| is below this times μ_g L^(dim-1) "
                      "(L the scene's length scale) ...");
    prm.declare_entry("Relative residual tolerance",
                      "1e-8",
                      Patterns::Double(0.),
                      "... or below this times |R| at the start of the step.");
    prm.declare_entry("Line search",
                      "true",
                      Patterns::Bool(),
                      "Backtracking on |R| (halving), which also rejects "
                      "trial states with det F <= 0.");
    prm.declare_entry("Max line search steps",
                      "8",
                      Patterns::Integer(0, 60),
                      "Halvings before the line search gives up.");
    prm.declare_entry("Extrapolate",
                      "true",
                      Patterns::Bool(),
                      "Start each step from the linear extrapolation of the "
                      "last two states (falls back to the last state if that "
                      "guess is inverted).");
    prm.declare_entry("Verbose",
                      "false",
                      Patterns::Bool(),
                      "Print |R| and the line-search step of every Newton "
                      "iteration; when a solve fails, central differences "
                      "of the potential and residual along its last update "
                      "against R.d and K d, and the term statistics that "
                      "change across them (a jump of the potential shows "
                      "as a difference that does not shrink with the "
                      "step).");
    prm.declare_entry(
      "Globalisation",
      "residual",
      Patterns::Selection("residual|energy|kinsol"),
      "residual: backtracking on |R|. energy: every step must decrease the "
      "incremental potential E + η/(2Δt)|u - u_n|²; a direction that does "
      "not descend is replaced by that of the shifted tangent K + λM "
      "(λ raised tenfold until it descends, lowered after full steps, "
      "at most 10⁸ times the ratio of the diagonals of K and M, kept "
      "from step to step). "
      "The converged state is the same; the path through an instability "
      "follows stable states. kinsol: SUNDIALS KINSOL's Newton with its "
      "line search on |R|², using the same residual, tangent, linear "
      "solver and det F check (for comparison).");
    prm.declare_entry("Max shifts",
                      "8",
                      Patterns::Integer(1, 30),
                      "With energy globalisation: tenfold raises of the "
                      "tangent shift λ per iteration before the step is "
                      "cut.");
    prm.declare_entry("KINSOL setup interval",
                      "1",
                      Patterns::Integer(1, 100),
                      "With Globalisation = kinsol: iterations between "
                      "rebuilds of the tangent and its preconditioner (1: "
                      "Newton; more: KINSOL's modified Newton).");
    prm.leave_subsection();
  }



  void
  NewtonParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Newton");
    max_iterations        = prm.get_integer("Max iterations");
    absolute_tolerance    = prm.get_double("Absolute residual tolerance");
    relative_tolerance    = prm.get_double("Relative residual tolerance");
    line_search           = prm.get_bool("Line search");
    max_line_search       = prm.get_integer("Max line search steps");
    extrapolate           = prm.get_bool("Extrapolate");
    verbose               = prm.get_bool("Verbose");
    const std::string g   = prm.get("Globalisation");
    globalisation         = g == "energy"   ? Globalisation::energy
                            : g == "kinsol" ? Globalisation::kinsol
                                            : Globalisation::residual;
    max_shifts            = prm.get_integer("Max shifts");
    kinsol_setup_interval = prm.get_integer("KINSOL setup interval");
    prm.leave_subsection();
    if (globalisation == Globalisation::energy && !line_search)
      throw InputError("Newton/Globalisation",
                       "energy globalisation needs the line search "
                       "(Line search = true)");
    if (absolute_tolerance == 0. && relative_tolerance == 0.)
      throw InputError("Newton/Relative residual tolerance",
                       "both residual tolerances are zero: Newton could "
                       "never converge");
  }



  void
  StepParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    prm.declare_entry("Initial step", "0.02", Patterns::Double(0.), "Δt₀.");
    prm.declare_entry("Minimum step",
                      "1e-5",
                      Patterns::Double(0.),
                      "Below this Δt the run stops with exit code 3.");
    prm.declare_entry("Maximum step",
                      "0.05",
                      Patterns::Double(0.),
                      "Δt never grows beyond this.");
    prm.declare_entry("Step growth factor",
                      "1.5",
                      Patterns::Double(1.),
                      "Δt is multiplied by this after an easy step.");
    prm.declare_entry("Easy Newton iterations",
                      "5",
                      Patterns::Integer(1),
                      "A step that converged in at most this many Newton "
                      "iterations is easy.");
    prm.declare_entry("Max cutbacks",
                      "12",
                      Patterns::Integer(0, 100),
                      "Consecutive halvings of Δt before the run stops "
                      "with exit code 3.");
    prm.leave_subsection();
  }



  void
  StepParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    initial_step  = prm.get_double("Initial step");
    minimum_step  = prm.get_double("Minimum step");
    maximum_step  = prm.get_double("Maximum step");
    growth_factor = prm.get_double("Step growth factor");
    easy_newton   = prm.get_integer("Easy Newton iterations");
    max_cutbacks  = prm.get_integer("Max cutbacks");
    prm.leave_subsection();
    if (!(initial_step > 0.))
      throw InputError("Time integration/Initial step",
                       "the initial step must be > 0");
    if (minimum_step > initial_step)
      throw InputError("Time integration/Minimum step",
                       "the minimum step exceeds the initial step");
    if (maximum_step < initial_step)
      throw InputError("Time integration/Maximum step",
                       "the maximum step is smaller than the initial step");
  }



  void
  ExplicitParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    prm.enter_subsection("Explicit");
    prm.declare_entry("Density",
                      "0.01",
                      Patterns::Double(),
                      "Fictitious density ρ per reference volume (units "
                      "μ_g t² / L²): smaller follows the equilibrium path "
                      "more closely and costs more steps (the stable step "
                      "grows as √ρ).");
    prm.declare_entry("Damping",
                      "10",
                      Patterns::Double(),
                      "γ (1/t) of the damping force ρ γ u̇; the explicit "
                      "run has no pseudo-viscosity (Viscosity is not used).");
    prm.declare_entry("Safety factor",
                      "0.9",
                      Patterns::Double(),
                      "Each step is this fraction of the stable step "
                      "2/ω_max, ω_max estimated by Lanczos iterations on "
                      "the lumped mass and the tangent (0 < factor <= 1).");
    prm.declare_entry("Report interval",
                      "0.01",
                      Patterns::Double(),
                      "Length in t of one reported step: one row of "
                      "statistics.csv and explicit.csv, and the state a "
                      "failed step is cut back to.");
    prm.declare_entry("Estimate interval",
                      "0.05",
                      Patterns::Double(),
                      "ω_max is estimated again after this much t (and "
                      "after every mesh change and cut-back).");
    prm.declare_entry("Lanczos iterations",
                      "24",
                      Patterns::Integer(2, 500),
                      "Iterations of each estimate of ω_max, each one "
                      "residual evaluation.");
    prm.declare_entry("Max cutbacks",
                      "6",
                      Patterns::Integer(0, 100),
                      "Consecutive halvings of the step (from the start of "
                      "the reported step) before the run stops with exit "
                      "code 3.");
    prm.declare_entry("Mass scaling size",
                      "0",
                      Patterns::Double(),
                      "A cell whose own largest frequency (reference "
                      "state, lumped mass) is above that of a cube of this "
                      "edge gets the density ρ times their ratio squared, so "
                      "that slivers and skewed cells of an imported mesh do "
                      "not set the step for all; 0 is off. The added mass is "
                      "reported; it slows only the motion of those cells.");
    prm.declare_entry("Mass scaling configuration",
                      "reference",
                      Patterns::Selection("deformed|reference"),
                      "reference: the frequencies of the mass scaling are "
                      "those of the undeformed mesh, for the whole run; "
                      "deformed: those of the cells as they are deformed, "
                      "evaluated again after every reported step, so that "
                      "cells that growth and creases make stiffer are made "
                      "heavier too (explicit.csv: scaled_mass). deformed "
                      "takes fewer steps and adds more mass, which slows "
                      "the snaps (doc/benchmarks.md).");
    prm.declare_entry("Contact mass scaling",
                      "0",
                      Patterns::Double(),
                      "Contact pairs may add at most this multiple of the "
                      "elastic ω²_max to the step bound: the lumped masses of "
                      "the surface nodes they press are raised to keep them "
                      "there (their momentum kept), for as long as a reported "
                      "step lasts; 0 is off, and the stiffest pair sets the "
                      "step. The added mass is written to explicit.csv.");
    prm.declare_entry("Matrix-free force",
                      "true",
                      Patterns::Bool(),
                      "Evaluate the internal force with deal.II MatrixFree "
                      "(sum factorisation, data stored once per mesh) "
                      "instead of FEValues at every step: the same force "
                      "up to round-off, about twice as fast on trilinear "
                      "hexahedra.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  void
  ExplicitParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    prm.enter_subsection("Explicit");
    density               = prm.get_double("Density");
    damping               = prm.get_double("Damping");
    safety_factor         = prm.get_double("Safety factor");
    report_interval       = prm.get_double("Report interval");
    estimate_interval     = prm.get_double("Estimate interval");
    lanczos_iterations    = prm.get_integer("Lanczos iterations");
    max_cutbacks          = prm.get_integer("Max cutbacks");
    mass_scaling_size     = prm.get_double("Mass scaling size");
    mass_scaling_deformed = prm.get("Mass scaling configuration") == "deformed";
    contact_mass_scaling  = prm.get_double("Contact mass scaling");
    matrix_free_force     = prm.get_bool("Matrix-free force");
    prm.leave_subsection();
    prm.leave_subsection();
    const std::string at = "Time integration/Explicit/";
    if (!(density > 0.))
      throw InputError(at + "Density", "the density must be > 0");
    if (!(damping >= 0.))
      throw InputError(at + "Damping", "the damping must be >= 0");
    if (!(safety_factor > 0. && safety_factor <= 1.))
      throw InputError(at + "Safety factor",
                       "the safety factor must lie in (0, 1]");
    if (!(report_interval > 0.))
      throw InputError(at + "Report interval",
                       "the report interval must be > 0");
    if (!(estimate_interval > 0.))
      throw InputError(at + "Estimate interval",
                       "the estimate interval must be > 0");
    if (!(mass_scaling_size >= 0.))
      throw InputError(at + "Mass scaling size",
                       "the mass scaling size must be >= 0");
    if (!(contact_mass_scaling >= 0.))
      throw InputError(at + "Contact mass scaling",
                       "the contact mass scaling must be >= 0");
  }



  void
  LinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Type",
                      "auto",
                      Patterns::Selection("auto|direct|cg|gmres"),
                      "direct: Trilinos Amesos (KLU). cg: CG with ML AMG "
                      "and the rigid-body near-null space; falls back to "
                      "GMRES if CG breaks down on an indefinite tangent. "
                      "gmres: GMRES with the same AMG. auto: direct below "
                      "the threshold, cg above.");
    prm.declare_entry("Direct solver threshold",
                      "5000",
                      Patterns::Integer(0),
                      "auto uses the direct solver up to this many DoFs. "
                      "Measured (doc/benchmarks.md): CG + AMG is as fast at "
                      "4k DoFs in 2D and 1.7x faster at 44k; in 3D the "
                      "direct solver is 35x slower already at 10k DoFs.");
    prm.declare_entry("Tolerance",
                      "1e-3",
                      Patterns::Double(0., 1.),
                      "Relative tolerance of the iterative solvers (upper "
                      "bound of the Eisenstat–Walker forcing term).");
    prm.declare_entry("Eisenstat-Walker",
                      "true",
                      Patterns::Bool(),
                      "Tighten the inner tolerance as Newton converges "
                      "(choice 2, γ = 0.9, exponent 2).");
    prm.declare_entry("Max iterations",
                      "2000",
                      Patterns::Integer(1),
                      "Iterations of CG or GMRES before the linear solve "
                      "counts as failed (the energy globalisation then "
                      "shifts the tangent, the others cut the step back).");
    prm.declare_entry("AMG aggregation threshold",
                      "1e-4",
                      Patterns::Double(0., 1.),
                      "ML's aggregation threshold: couplings weaker than "
                      "this (relative) are dropped when the AMG coarsens.");
    prm.declare_entry("AMG smoother sweeps",
                      "2",
                      Patterns::Integer(1),
                      "Sweeps of ML's Chebyshev smoother per level.");
    prm.leave_subsection();
  }



  void
  LinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    const std::string t   = prm.get("Type");
    type                  = t == "direct"  ? Type::direct
                            : t == "cg"    ? Type::cg
                            : t == "gmres" ? Type::gmres
                                           : Type::automatic;
    direct_threshold      = prm.get_integer("Direct solver threshold");
    tolerance             = prm.get_double("Tolerance");
    eisenstat_walker      = prm.get_bool("Eisenstat-Walker");
    max_iterations        = prm.get_integer("Max iterations");
    aggregation_threshold = prm.get_double("AMG aggregation threshold");
    smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
    prm.leave_subsection();
  }
} // namespace sulcus
