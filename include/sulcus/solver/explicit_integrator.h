#ifndef sulcus_solver_explicit_integrator_h
#define sulcus_solver_explicit_integrator_h

#include <sulcus/solver/damped_dynamics.h>
#include <sulcus/solver/solver_parameters.h>
#include <sulcus/solver/time_integrator.h>

#include <fstream>
#include <memory>
#include <optional>

namespace sulcus
{
  /**
   * `Time integration/Method = explicit`: the damped dynamics
   * ρ ü + ρ γ u̇ + R(u, t) = 0 (DampedDynamics), whose state follows the
   * equilibrium path of the growing body when ρ is small and the damping
   * removes what the growth and the folding excite: the method of the
   * paper's own brain codes, with a step computed from the spectrum
   * instead of a fixed fraction of a cell estimate.
   *
   * One advance() covers a reported step of `Report interval` in t with
   * equal leapfrog steps of at most `Safety factor` × 2/ω_max (ω_max
   * estimated at its start every `Estimate interval`, after a mesh change
   * and a cut-back, and when min det F fell below 0.8 of its value at the
   * last estimate). A reported step fails when det F <= 0 anywhere
   * or the kinetic energy runs away (both decided over all ranks); it is
   * then taken again from its start with half the step, twice the
   * damping and a new estimate, `Max cutbacks` times at most, before the stage
   * ends with exit code 3 and the last good state written. explicit.csv records
   * per reported step the steps, the stable step and the kinetic energy against
   * the elastic one.
   */
  template <int dim>
  class ExplicitIntegrator : public TimeIntegrator<dim>
  {
  public:
    ExplicitIntegrator();
    ~ExplicitIntegrator() override;

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm) override;

    void
    initialize(const IntegratorAccess<dim> &access) override;

    void
    reinit() override;

    TrilinosWrappers::MPI::Vector &
    solution() override;

    std::vector<TrilinosWrappers::MPI::Vector *>
    state_vectors() override;

    Assembly
    start(double t0) override;

    StepReport
    advance(double t, double end) override;

    bool
    may_adapt() const override;

    Reequilibration
    reequilibrate(double t) override;

    void
    save_state(CheckpointRecord &record) const override;

    void
    load_state(const CheckpointRecord &record) override;

    std::size_t
    memory_consumption() const override;

  private:
    /** What integrate() did. */
    struct Leg
    {
      std::string failure;
      /**
       * If > 0: stopped because contact candidates came near and their
       * stiffness raised the bound of ω²_max to this.
       */
      double       stiffened = 0.;
      Assembly     state;
      unsigned int steps = 0;
      /** Largest mass added by contact mass scaling, over the mass. */
      double contact_mass = 0.;
    };

    /** Leapfrog from @p t0 to @p t1 in equal steps of the current scale. */
    Leg
    integrate(double t0, double t1);

    /** A new ω_max at (u, @p t); the stable step follows. */
    void
    estimate(double t);

    /** One row of explicit.csv (rank 0). */
    void
    write_row(double t, const Leg &leg, unsigned int cutbacks);

    ExplicitParameters                   prm_;
    std::optional<IntegratorAccess<dim>> access;
    std::unique_ptr<DampedDynamics<dim>> dynamics;
    TrilinosWrappers::MPI::Vector        u;
    TrilinosWrappers::MPI::Vector        v;
    TrilinosWrappers::MPI::Vector        u_start;
    TrilinosWrappers::MPI::Vector        v_start;
    /** 2/ω_max of the last estimate, when it was made, and ω²_max. */
    double stable_step  = 0.;
    double estimated_at = -1.;
    double omega_square = 0.;
    /** The Lanczos part of omega_square (the present tangent). */
    double omega_elastic = 0.;
    /** The step is scale × safety × stable step (halved per cut-back). */
    double step_scale = 1.;
    /** (upper - Ritz) / Ritz of the last estimate. */
    double last_gap = 0.;
    /** The share of ω²_max from couplings not yet acting (contact). */
    double coupling_share = 0.;
    /** Whether a term may add couplings between estimates (contact). */
    bool has_couplings = false;
    /** Whether the mass scaling follows the deformation. */
    bool
    deformed_scaling() const
    {
      return prm_.mass_scaling_size > 0. && prm_.mass_scaling_deformed;
    }
    /**
     * Mass scaling on the cells as @p u deforms them (if it follows the
     * deformation), @p v adjusted if @p keep_energy (see
     * DampedDynamics::follow_deformation()); a mass that fell calls for a
     * new estimate.
     */
    void
    follow_deformation(bool keep_energy);
    /** The mass added by the mass scaling, over the unscaled mass. */
    double scaled_mass = 0.;
    /** Whether contact mass scaling is on (and there is contact). */
    bool
    contact_scaling() const
    {
      return has_couplings && prm_.contact_mass_scaling > 0.;
    }
    /** min det F of the last accepted state and at the last estimate. */
    double last_min_J      = 1.;
    double estimated_min_J = 1.;
    /** Elastic energy of the last accepted state. */
    double last_energy = 0.;
    /** Where the reported step under way started. */
    double        row_start = 0.;
    std::ofstream csv;
  };
} // namespace sulcus

#endif
