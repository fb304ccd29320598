#ifndef sulcus_solver_damped_dynamics_h
#define sulcus_solver_damped_dynamics_h

#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_vector.h>

#include <sulcus/model/model.h>

#include <array>
#include <type_traits>

namespace sulcus
{
  using namespace dealii;

  template <int dim>
  class Discretisation;

  /** An estimate of ω²_max, the largest eigenvalue of M⁻¹ K. */
  struct FrequencyEstimate
  {
    /** The largest Ritz value: a lower bound (up to round-off). */
    double ritz = 0.;
    /**
     * The Ritz value plus its residual norm: the distance to the nearest
     * eigenvalue is at most that, so an upper bound once the largest
     * Ritz pair has found the top of the spectrum.
     */
    double upper = 0.;
    /**
     * Model::frequency_bound(): what the contact pairs, those that push
     * and those that may engage, add (with estimate_without_contact() the
     * Lanczos operator leaves them out, and upper is the body's own).
     * Since the largest eigenvalue of a sum of positive semi-definite
     * operators is at most the sum of theirs, upper + couplings bounds
     * ω²_max until the next estimate.
     */
    double       couplings  = 0.;
    unsigned int iterations = 0;

    /** The bound of ω²_max that sets the stable step. */
    double
    omega_square() const
    {
      return upper + couplings;
    }
  };

  /**
   * The numerics of the damped dynamics ρ ü + ρ γ u̇ + R(u, t) = 0 of the
   * explicit integrator, apart from its step control so that a test can
   * drive them at any step: the lumped mass ρ M_L (row sums, condensed
   * through the constraints), the force R from the Model's residual (no
   * matrix), one leapfrog step, the kinetic energy, and the estimate of
   * ω_max from which the stable step 2/ω_max follows.
   *
   * The leapfrog step with the damping averaged over the step,
   *   (1 + γΔt/2) v⁺ = (1 - γΔt/2) v - Δt M⁻¹ R(u),   u⁺ = u + Δt v⁺,
   * is stable for Δt ω_max <= 2 whatever γ (the roots of its
   * characteristic polynomial have product (1 - γΔt/2)/(1 + γΔt/2) and
   * leave the unit disk through -1 exactly at Δt ω = 2), so the step limit
   * is a property of M and K alone. ω²_max is the largest eigenvalue of
   * M^-1/2 K M^-1/2, found by Lanczos iterations whose products K y are
   * directional differences of the residual: every term is in it (with
   * contact mass scaling all but contact, which comes in through its own
   * bound, coupling_bound(): a penalty at a few light surface nodes would
   * otherwise be taken for the stiffness of the body, and the scaling
   * could not limit it), and no matrix is assembled.
   */
  template <int dim>
  class DampedDynamics
  {
  public:
    DampedDynamics(const Discretisation<dim> &discretisation,
                   Model<dim>                &model,
                   TimerOutput               &timer);

    /**
     * Whether estimate_frequency() leaves contact out of its operator
     * (its stiffness then enters through coupling_bound() alone): for the
     * contact mass scaling, which limits that bound. Off by default: the
     * Lanczos operator has every term, the bound is added on top.
     */
    void
    estimate_without_contact(bool without);

    /** What reinit() did to the mass. */
    struct MassScaling
    {
      /** Share of the cells with a raised density. */
      double scaled_cells = 0.;
      /** Added mass over the mass without scaling. */
      double added_mass = 0.;
      /**
       * The edge of the cube whose own frequency is that of the stiffest
       * cell (before scaling): what a scaling size has to exceed to act.
       */
      double stiffest_size = 0.;
      /**
       * follow_deformation(): the smallest ratio of a new lumped mass to
       * the one before, without contact mass scaling (below 1: the
       * spectrum may have risen).
       */
      double lightest = 1.;
    };

    /**
     * The mesh changed (or the density): mass, masks and scratch. A cell
     * whose own largest frequency ω_e (ElementFrequency) is above that of
     * a cube of edge @p scaling_size (0: none) of the same material gets
     * the density ρ (ω_e / ω_cube)², which brings its own limit to the
     * cube's.
     */
    MassScaling
    reinit(double density, double scaling_size = 0.);

    /**
     * The mass scaling of reinit() evaluated again on the cells deformed
     * by @p u (ElementFrequency on the deformed cell): growth and creases
     * make cells stiffer as the run goes, and the masses follow. Where a
     * mass grows @p v keeps its momentum, where it falls its velocity, so
     * the kinetic energy never grows; no @p v: the masses alone (a mesh
     * just made, a resumed run). Collective.
     */
    MassScaling
    follow_deformation(const TrilinosWrappers::MPI::Vector &u,
                       TrilinosWrappers::MPI::Vector       *v);

    /**
     * R(@p u) at @p t into residual() (the model moved to t, contact
     * candidates refreshed for @p u): energy, validity, min det F.
     */
    Assembly
    evaluate(const TrilinosWrappers::MPI::Vector &u, double t);

    /** The residual of the last evaluate(). */
    const TrilinosWrappers::MPI::Vector &
    residual() const;

    /**
     * One leapfrog step of length @p dt with damping @p gamma from the
     * residual at @p u (evaluate() called for this u): v and u updated, the
     * constraints applied to u.
     */
    void
    step(TrilinosWrappers::MPI::Vector &u,
         TrilinosWrappers::MPI::Vector &v,
         double                         dt,
         double                         gamma) const;

    /** ½ vᵀ ρ M_L v over the unconstrained DoFs. */
    double
    kinetic_energy(const TrilinosWrappers::MPI::Vector &v) const;

    /**
     * ω²_max at (@p u, @p t) by @p iterations Lanczos steps from a fixed
     * pseudo-random start (a function of each DoF's support point and
     * component, so that the estimate does not depend on the partition). Leaves
     * residual() at @p u.
     */
    FrequencyEstimate
    estimate_frequency(const TrilinosWrappers::MPI::Vector &u,
                       double                               t,
                       unsigned int                         iterations);

    /** Model::frequency_bound() for this lumped mass (collective). */
    double
    coupling_bound() const;

    /** What limit_coupling() left. */
    struct CouplingLimit
    {
      /** coupling_bound() of the raised mass: at most the limit. */
      double bound = 0.;
      /** The mass added since reinit(), over the whole mass. */
      double added_mass = 0.;
    };

    /**
     * Contact mass scaling: raise the lumped masses of the surface nodes
     * that contact pairs press (Model::raise_mass()) so that
     * coupling_bound() is at most @p omega_square. Where a mass grows, @p v
     * keeps its momentum (the kinetic energy falls: nothing is injected).
     * Collective; one pass over the couplings also gives the bound.
     */
    CouplingLimit
    limit_coupling(double omega_square, TrilinosWrappers::MPI::Vector &v);

    /**
     * The masses of reinit() again; the velocity is kept, so the kinetic
     * energy of the nodes that were heavier falls.
     */
    void
    restore_mass();

    /** Bytes of the masses and work vectors on this rank. */
    std::size_t
    memory_consumption() const;

  private:
    /**
     * ρ M_L with the mass scaling of each cell into mass, the cells
     * taken in the reference configuration or displaced by @p
     * displacement (ghosted); returns what the scaling did.
     */
    MassScaling
    assemble_mass(const TrilinosWrappers::MPI::Vector *displacement);

    /**
     * @p result = M^-1/2 K M^-1/2 @p w at @p state, K by a directional
     * difference of the residual of the spectral terms, which is
     * @p state_force at @p state.
     */
    void
    apply_scaled_tangent(const TrilinosWrappers::MPI::Vector &state,
                         const TrilinosWrappers::MPI::Vector &state_force,
                         const TrilinosWrappers::MPI::Vector &w,
                         TrilinosWrappers::MPI::Vector       &result);

    const Discretisation<dim> &disc;
    Model<dim>                &model;
    TimerOutput               &timer;
    bool                       has_contact;
    /**
     * The terms of the estimate: all, or all but contact, whose springs
     * coupling_bound() bounds (Term::bounds_its_frequency()).
     */
    TermSet spectral_terms;
    /**
     * The mass just assembled becomes the one each reported step starts
     * from (and the total the added mass is measured against).
     */
    void
    keep_as_base_mass();

    /** 1 / mass on the free DoFs (0 where constrained). */
    void
    update_inverse_mass();

    /**
     * The Lanczos start vector: a pseudo-random value of every free owned
     * DoF's support point and component, made when an estimate needs it
     * (a cell loop: no map of all support points, no stored copy).
     */
    void
    lanczos_start(TrilinosWrappers::MPI::Vector &q) const;

    /**
     * ρ M_L (with contact mass scaling, raised at pressed nodes; base_mass
     * is that of reinit()), and 1 / (ρ M_L) on the free DoFs (0 where
     * constrained).
     */
    TrilinosWrappers::MPI::Vector mass;
    TrilinosWrappers::MPI::Vector base_mass;
    /** The sum of base_mass over all DoFs. */
    double total_mass = 0.;
    /** ρ and the mass scaling size of reinit(). */
    double                        mass_density      = 0.;
    double                        mass_scaling_size = 0.;
    TrilinosWrappers::MPI::Vector inverse_mass;
    TrilinosWrappers::MPI::Vector force;
    /** Residual of the last evaluate(). */
    TrilinosWrappers::MPI::Vector         base_force;
    mutable TrilinosWrappers::MPI::Vector scratch;

    /**
     * The vectors above, for reinit() and memory_consumption() (const
     * pointers for a const @p self).
     */
    template <typename Self>
    static auto
    owned_vectors(Self &self)
    {
      using Pointer = std::conditional_t<std::is_const_v<Self>,
                                         const TrilinosWrappers::MPI::Vector *,
                                         TrilinosWrappers::MPI::Vector *>;
      return std::array<Pointer, 6>{{&self.mass,
                                     &self.base_mass,
                                     &self.inverse_mass,
                                     &self.force,
                                     &self.base_force,
                                     &self.scratch}};
    }
  };
} // namespace sulcus

#endif
