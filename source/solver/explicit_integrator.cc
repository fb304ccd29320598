#include <deal.II/base/mpi.h>

#include <sulcus/base/record_file.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/solver/explicit_integrator.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sulcus
{
  template <int dim>
  ExplicitIntegrator<dim>::ExplicitIntegrator() = default;



  template <int dim>
  ExplicitIntegrator<dim>::~ExplicitIntegrator() = default;



  template <int dim>
  void
  ExplicitIntegrator<dim>::declare_parameters(ParameterHandler &prm)
  {
    ExplicitParameters::declare_parameters(prm);
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm_.parse_parameters(prm);
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::initialize(const IntegratorAccess<dim> &a)
  {
    access.emplace(a);
    dynamics = std::make_unique<DampedDynamics<dim>>(a.discretisation,
                                                     a.model,
                                                     a.timer);
    // Thousands of residuals per mesh: worth a matrix-free force.
    a.model.use_matrix_free(prm_.matrix_free_force);
    has_couplings = a.model.has_term("self-contact");
    // The contact mass scaling limits what the pairs add to the body's
    // own ω²: the estimate must not count them in the body.
    dynamics->estimate_without_contact(contact_scaling());
    for (auto *vector : {&u, &v, &u_start, &v_start})
      a.discretisation.reinit_owned(*vector);
    if (Utilities::MPI::this_mpi_process(a.discretisation.comm) == 0)
      open_record_file(csv,
                       a.output_directory + "/explicit.csv",
                       "t,steps,dt,stable_step,omega_max,lanczos_gap,"
                       "coupling_share,kinetic_energy,elastic_energy,"
                       "kinetic_ratio,cutbacks,contact_mass,scaled_mass",
                       a.resumed);
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::reinit()
  {
    const auto scaling = dynamics->reinit(prm_.density, prm_.mass_scaling_size);
    if (prm_.mass_scaling_size > 0.)
      access->pcout << "explicit: mass scaling below cells of "
                    << prm_.mass_scaling_size << " raises the density of "
                    << std::setprecision(3) << 100. * scaling.scaled_cells
                    << " % of the cells and adds " << 100. * scaling.added_mass
                    << " % to the mass (the stiffest cell acts like a cube of "
                    << scaling.stiffest_size << ")"
                    << (deformed_scaling() ? " before it deforms" : "")
                    << std::endl;
    scaled_mass = scaling.added_mass;
    // The spectrum of the new mesh is not that of the old one.
    estimated_at = -1.;
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::follow_deformation(const bool keep_energy)
  {
    if (!deformed_scaling())
      return;
    const auto scaling
      = dynamics->follow_deformation(u, keep_energy ? &v : nullptr);
    scaled_mass = scaling.added_mass;
    // Masses that rose only lower the spectrum; one that fell by more than
    // the safety factor covers may raise it.
    if (scaling.lightest < 0.9)
      estimated_at = -1.;
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector &
  ExplicitIntegrator<dim>::solution()
  {
    return u;
  }



  template <int dim>
  std::vector<TrilinosWrappers::MPI::Vector *>
  ExplicitIntegrator<dim>::state_vectors()
  {
    return {&u, &v};
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::estimate(const double t)
  {
    const FrequencyEstimate e
      = dynamics->estimate_frequency(u, t, prm_.lanczos_iterations);
    // With contact mass scaling the pressed nodes are made heavier until
    // the pairs add no more than that share.
    const double couplings
      = contact_scaling()
          ? std::min(e.couplings, prm_.contact_mass_scaling * e.upper)
          : e.couplings;
    omega_square   = e.upper + couplings;
    omega_elastic  = e.upper;
    coupling_share = omega_square > 0. ? couplings / omega_square : 0.;
    // Without stiffness (a body at rest with nothing to resist) the step
    // is limited by the report interval alone.
    stable_step
      = omega_square > 0. ? 2. / std::sqrt(omega_square) : prm_.report_interval;
    estimated_at    = t;
    estimated_min_J = last_min_J;
    last_gap        = e.ritz > 0. ? (e.upper - e.ritz) / e.ritz : 0.;
  }



  template <int dim>
  Assembly
  ExplicitIntegrator<dim>::start(const double t0)
  {
    v = 0.;
    // A stage may start deformed (its state carried over).
    follow_deformation(false);
    const Assembly a = dynamics->evaluate(u, t0);
    last_energy      = a.energy;
    last_min_J       = a.min_J;
    estimate(t0);
    return a;
  }



  template <int dim>
  typename ExplicitIntegrator<dim>::Leg
  ExplicitIntegrator<dim>::integrate(const double t0, const double t1)
  {
    const double longest = step_scale * prm_.safety_factor * stable_step;
    const auto   n       = static_cast<unsigned int>(
      std::max(1., std::ceil((t1 - t0) / longest - 1e-9)));
    const double dt = (t1 - t0) / n;
    Leg          leg;
    double       largest_energy = last_energy;
    // A mode beyond the stable step grows by a factor of order ten per
    // step; the kinetic energy of a snap is bounded by the elastic energy
    // it releases. So: ten times the elastic energy and the kinetic energy
    // of the mean motion since the start of the leg is a run-away.
    const auto runaway = [&](const double elapsed)
    {
      TrilinosWrappers::MPI::Vector mean_velocity = u;
      mean_velocity.add(-1., u_start);
      mean_velocity /= elapsed;
      const double kinetic = dynamics->kinetic_energy(v);
      const double bound
        = 10. * (largest_energy + dynamics->kinetic_energy(mean_velocity));
      return !std::isfinite(kinetic) || kinetic > bound;
    };
    for (unsigned int k = 0;; ++k)
    {
      const double   t = k == n ? t1 : t0 + k * dt;
      const Assembly a = dynamics->evaluate(u, t);
      if (!a.valid)
      {
        std::ostringstream s;
        s << invalid_state_description(a, dim) << " at t = " << t
          << " (explicit step " << k << " of " << n << ")";
        leg.failure = s.str();
        return leg;
      }
      largest_energy = std::max(largest_energy, a.energy);
      if (k > 0 && (k % 16 == 0 || k == n) && runaway(t - t0))
      {
        std::ostringstream s;
        s << "the kinetic energy ran away at t = " << t << " (explicit step "
          << k << " of " << n << ", dt " << dt << ")";
        leg.failure = s.str();
        return leg;
      }
      // Contact candidates that came near since the estimate may make the
      // step too long before they push (a slave of a snapping fold crosses
      // the skin in a few steps): checked at every step, the leg is taken
      // again with a new estimate.
      if (k < n && has_couplings)
      {
        double couplings = 0.;
        if (contact_scaling())
        {
          const auto limit = dynamics->limit_coupling(prm_.contact_mass_scaling
                                                        * omega_elastic,
                                                      v);
          leg.contact_mass = std::max(leg.contact_mass, limit.added_mass);
          couplings        = limit.bound;
        }
        else
          couplings = dynamics->coupling_bound();
        const double omega2 = omega_elastic + couplings;
        if (dt * std::sqrt(omega2) > 2. * prm_.safety_factor * step_scale)
        {
          leg.stiffened = omega2;
          return leg;
        }
      }
      if (k == n)
      {
        leg.state = a;
        leg.steps = n;
        return leg;
      }
      // A cut-back leg is damped more (γ / scale): what failed is often a
      // fast local motion (a wall snapping shut, a cell collapsing) that a
      // shorter step alone would only resolve, not stop.
      dynamics->step(u, v, dt, prm_.damping / step_scale);
    }
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::write_row(const double       t,
                                     const Leg         &leg,
                                     const unsigned int cutbacks)
  {
    const double kinetic = dynamics->kinetic_energy(v);
    if (!csv.is_open())
      return;
    const double dt = leg.steps > 0 ? (t - row_start) / leg.steps : 0.;
    csv << std::setprecision(10) << t << ',' << leg.steps << ',' << dt << ','
        << stable_step << ',' << std::sqrt(omega_square) << ',' << last_gap
        << ',' << coupling_share << ',' << kinetic << ',' << leg.state.energy
        << ',' << (leg.state.energy > 0. ? kinetic / leg.state.energy : 0.)
        << ',' << cutbacks << ',' << leg.contact_mass << ',' << scaled_mass
        << '\n'
        << std::flush;
  }



  template <int dim>
  StepReport
  ExplicitIntegrator<dim>::advance(const double t, const double end)
  {
    StepReport   report;
    const double interval = prm_.report_interval;
    // No sliver of a reported step at the end of the stage.
    const double target   = end - t < 1.5 * interval ? end : t + interval;
    u_start               = u;
    v_start               = v;
    row_start             = t;
    unsigned int restarts = 0;
    for (;;)
    {
      // Each leg starts from the unscaled mass: a node stays heavier only
      // while a pair presses it.
      if (contact_scaling())
        dynamics->restore_mass();
      // Compressed cells are stiffer: a fold that forms raises ω_max
      // before the next estimate is due.
      if (estimated_at < 0.
          || t - estimated_at >= prm_.estimate_interval - 1e-12
          || last_min_J < 0.8 * estimated_min_J)
        estimate(t);
      const Leg leg = integrate(t, target);
      if (leg.failure.empty() && !(leg.stiffened > 0.))
      {
        report.accepted       = true;
        report.t              = target;
        report.dt             = target - t;
        report.explicit_steps = leg.steps;
        report.state          = leg.state;
        last_energy           = leg.state.energy;
        last_min_J            = leg.state.min_J;
        access->model.step_accepted(u, report.dt);
        // The cells as this step left them set the masses of the next.
        follow_deformation(true);
        write_row(target, leg, report.cutbacks);
        // Back towards the full step after a cut-back.
        step_scale = std::min(1., 2. * step_scale);
        return report;
      }
      u = u_start;
      v = v_start;
      if (leg.stiffened > 0.)
      {
        // The bound found on the way holds from the start of the leg on,
        // until the next estimate, with a margin for the pairs that come
        // near later in the leg: each restart raises ω²_max by 1.25 at
        // least, so a few suffice.
        if (++restarts > 20)
        {
          report.failure = "contact candidates kept shortening the step at "
                           "t = "
                           + std::to_string(t);
          report.t = t;
          return report;
        }
        omega_square   = 1.25 * std::max(leg.stiffened, omega_square);
        coupling_share = (omega_square - omega_elastic) / omega_square;
        stable_step    = 2. / std::sqrt(omega_square);
        continue;
      }
      ++report.cutbacks;
      access->pcout << "  cut back at t=" << t << ": " << leg.failure
                    << "; step scale " << step_scale << " -> " << step_scale / 2
                    << ", damping " << prm_.damping / step_scale << " -> "
                    << 2. * prm_.damping / step_scale << std::endl;
      step_scale /= 2.;
      if (report.cutbacks > prm_.max_cutbacks)
      {
        std::ostringstream s;
        s << "cannot grow past t = " << t << ": " << leg.failure
          << " even with " << step_scale * 2 << " of the stable step after "
          << report.cutbacks - 1
          << " cut-backs; the last good state is written";
        report.failure = s.str();
        report.t       = t;
        return report;
      }
      // The spectrum may have changed within the failed step (a contact
      // that stiffened it): estimate again at its start.
      estimated_at = -1.;
    }
  }



  template <int dim>
  bool
  ExplicitIntegrator<dim>::may_adapt() const
  {
    // The dynamics carry the state through a snap; a mesh change transfers
    // the velocity with it.
    return true;
  }



  template <int dim>
  Reequilibration
  ExplicitIntegrator<dim>::reequilibrate(const double t)
  {
    // Nothing to solve: the transferred state and velocity go on, with a
    // step from the new mesh's spectrum.
    Reequilibration result;
    const Assembly  a          = dynamics->evaluate(u, t);
    result.transferred_energy  = a.energy;
    result.equilibrated_energy = a.energy;
    if (!a.valid)
      result.failure = "det F <= 0 in the transferred state";
    else
      follow_deformation(false);
    last_energy = a.energy;
    last_min_J  = a.min_J;
    estimate(t);
    return result;
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::save_state(CheckpointRecord &record) const
  {
    record.set("integrator.stable_step", stable_step);
    record.set("integrator.estimated_at", estimated_at);
    record.set("integrator.omega_square", omega_square);
    record.set("integrator.omega_elastic", omega_elastic);
    record.set("integrator.step_scale", step_scale);
    record.set("integrator.last_gap", last_gap);
    record.set("integrator.coupling_share", coupling_share);
    record.set("integrator.last_min_J", last_min_J);
    record.set("integrator.estimated_min_J", estimated_min_J);
    record.set("integrator.last_energy", last_energy);
  }



  template <int dim>
  void
  ExplicitIntegrator<dim>::load_state(const CheckpointRecord &record)
  {
    stable_step     = record.number("integrator.stable_step");
    estimated_at    = record.number("integrator.estimated_at");
    omega_square    = record.number("integrator.omega_square");
    omega_elastic   = record.number("integrator.omega_elastic");
    step_scale      = record.number("integrator.step_scale");
    last_gap        = record.number("integrator.last_gap");
    coupling_share  = record.number("integrator.coupling_share");
    last_min_J      = record.number("integrator.last_min_J");
    estimated_min_J = record.number("integrator.estimated_min_J");
    last_energy     = record.number("integrator.last_energy");
    // The masses are those of the state written (they followed it before
    // it was written), and the estimate is due when it was.
    const double due = estimated_at;
    follow_deformation(false);
    estimated_at = due;
  }



  template <int dim>
  std::size_t
  ExplicitIntegrator<dim>::memory_consumption() const
  {
    std::size_t bytes = dynamics ? dynamics->memory_consumption() : 0;
    for (const auto *w : {&u, &v, &u_start, &v_start})
      bytes += w->memory_consumption();
    return bytes;
  }



  template class ExplicitIntegrator<2>;
  template class ExplicitIntegrator<3>;
} // namespace sulcus

SULCUS_REGISTER_TIME_INTEGRATOR(
  sulcus::ExplicitIntegrator,
  "explicit",
  "damped dynamics ρ ü + ρ γ u̇ + R = 0 with a lumped mass, leapfrog steps "
  "of a fraction of the stable step 2/ω_max (ω_max by Lanczos iterations), "
  "cut back from the start of a reported step when det F <= 0 or the "
  "kinetic energy runs away (subsection Time integration/Explicit).")
