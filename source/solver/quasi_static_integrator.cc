#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/solver/quasi_static_integrator.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sulcus
{
  template <int dim>
  QuasiStaticIntegrator<dim>::QuasiStaticIntegrator() = default;



  template <int dim>
  QuasiStaticIntegrator<dim>::~QuasiStaticIntegrator() = default;



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::declare_parameters(ParameterHandler &prm)
  {
    StepParameters::declare_parameters(prm);
    NewtonParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::parse_parameters(ParameterHandler &prm)
  {
    step_prm.parse_parameters(prm);
    newton_prm.parse_parameters(prm);
    linear_prm.parse_parameters(prm);
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::initialize(const IntegratorAccess<dim> &a)
  {
    access.emplace(a);
    newton = std::make_unique<NewtonSolver<dim>>(
      newton_prm, linear_prm, a.discretisation, a.model, a.timer, a.pcout);
    for (auto *v : {&u, &old_solution, &older_solution})
      a.discretisation.reinit_owned(*v);
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::reinit()
  {
    newton->reinit();
    newton->set_residual_scale(
      access->model.profile().mu_gray
      * std::pow(access->scene.length_scale(), dim - 1));
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector &
  QuasiStaticIntegrator<dim>::solution()
  {
    return u;
  }



  template <int dim>
  std::vector<TrilinosWrappers::MPI::Vector *>
  QuasiStaticIntegrator<dim>::state_vectors()
  {
    return {&u, &old_solution, &older_solution};
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::prepare_step(
    const TrilinosWrappers::MPI::Vector &state,
    const TrilinosWrappers::MPI::Vector *end)
  {
    access->model.prepare_step(state, end);
    if (access->model.couplings_changed())
      newton->reinit();
  }



  template <int dim>
  Assembly
  QuasiStaticIntegrator<dim>::start(const double t0)
  {
    // No step has a length yet: the viscous term is off.
    access->model.set_time(t0, 0.);
    prepare_step(u);
    const Assembly a = newton->assemble(u, false);
    dt               = step_prm.initial_step;
    return a;
  }



  template <int dim>
  NewtonResult
  QuasiStaticIntegrator<dim>::solve_step(const double t, const double step)
  {
    Model<dim> &model = access->model;
    model.set_time(t, step);
    prepare_step(old_solution);
    model.apply_boundary_values(t, u);
    Assembly a = newton->assemble(u, true);
    if (!a.valid)
    {
      // The extrapolated guess is inverted somewhere: start from the last
      // state instead.
      u = old_solution;
      model.apply_boundary_values(t, u);
      a = newton->assemble(u, true);
      if (!a.valid)
      {
        NewtonResult result;
        result.failure
          = invalid_state_description(a, dim) + " at the start of the step";
        return result;
      }
    }
    // A converged state that moved beyond what the configuration data
    // (contact candidates) were made for is solved again from the start of
    // the step, with data that cover the way to it: a state found without
    // the contacts it met on the way may have gone through the surface.
    NewtonResult result;
    for (unsigned int pass = 0;; ++pass)
    {
      const NewtonResult r = newton->solve(u, a);
      result.iterations += r.iterations;
      result.linear_iterations += r.linear_iterations;
      result.converged = r.converged;
      result.failure   = r.failure;
      result.state     = r.state;
      if (!r.converged || model.state_covered(u))
        return result;
      if (pass == 2)
      {
        result.converged = false;
        result.failure   = "the state moved beyond the contact candidates "
                           "three times in one step";
        return result;
      }
      prepare_step(old_solution, &u);
      u = old_solution;
      model.apply_boundary_values(t, u);
      a = newton->assemble(u, true);
    }
  }



  template <int dim>
  StepReport
  QuasiStaticIntegrator<dim>::advance(const double t, const double end)
  {
    Model<dim> &model = access->model;
    StepReport  report;
    bool        extrapolate = newton_prm.extrapolate;
    for (unsigned int consecutive = 0;;)
    {
      dt           = std::min(dt, end - t);
      old_solution = u;
      model.set_previous_state(old_solution);
      const bool extrapolated = extrapolate && steps > 0 && dt_older > 0.;
      if (extrapolated)
      {
        u.add(dt / dt_older, old_solution);
        u.add(-dt / dt_older, older_solution);
      }
      const NewtonResult r = solve_step(t + dt, dt);
      if (!r.converged && extrapolated)
      {
        // After a snap or a change of contacts the last two states point
        // the wrong way: the same step from the last state, before cutting
        // it back.
        u           = old_solution;
        extrapolate = false;
        continue;
      }
      if (r.converged)
      {
        older_solution = old_solution;
        dt_older       = dt;
        ++steps;
        model.step_accepted(u, dt);
        report.accepted          = true;
        report.t                 = t + dt;
        report.dt                = dt;
        report.newton_iterations = r.iterations;
        report.linear_iterations = r.linear_iterations;
        report.state             = r.state;
        last_cutbacks            = report.cutbacks;
        if (r.iterations <= step_prm.easy_newton)
          dt = std::min(dt * step_prm.growth_factor, step_prm.maximum_step);
        return report;
      }
      u = old_solution;
      ++report.cutbacks;
      ++consecutive;
      access->pcout << "  cut back at t=" << t + dt << ": " << r.failure
                    << "; dt " << dt << " -> " << dt / 2 << std::endl;
      dt /= 2.;
      if (consecutive > step_prm.max_cutbacks || dt < step_prm.minimum_step)
      {
        std::ostringstream s;
        s << "cannot grow past t = " << t << ": " << r.failure
          << " even with dt = " << 2 * dt << "; one more cut-back would ";
        if (consecutive > step_prm.max_cutbacks)
          s << "exceed Max cutbacks (" << step_prm.max_cutbacks << ")";
        else
          s << "go below Minimum step (" << step_prm.minimum_step << ")";
        s << "; the last converged state is written";
        report.failure = s.str();
        report.t       = t;
        return report;
      }
    }
  }



  template <int dim>
  bool
  QuasiStaticIntegrator<dim>::may_adapt() const
  {
    // Short steps or cut-backs mean the state is snapping from one branch
    // to another: a mesh change there would perturb the path (and the
    // transfer of a crease may invert cells).
    return last_cutbacks == 0 && dt_older >= 0.1 * step_prm.maximum_step;
  }



  template <int dim>
  Reequilibration
  QuasiStaticIntegrator<dim>::reequilibrate(const double t)
  {
    Model<dim> &model = access->model;
    model.set_time(t, dt);
    Reequilibration result;
    result.transferred_energy  = newton->assemble(u, false).energy;
    result.equilibrated_energy = result.transferred_energy;
    old_solution               = u;
    model.set_previous_state(old_solution);
    const NewtonResult r     = solve_step(t, dt);
    result.newton_iterations = r.iterations;
    if (r.converged)
      result.equilibrated_energy = r.state.energy;
    else
    {
      u              = old_solution;
      result.failure = r.failure;
    }
    return result;
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::save_state(CheckpointRecord &record) const
  {
    record.set("integrator.dt", dt);
    record.set("integrator.dt_older", dt_older);
    record.set("integrator.steps", steps);
    record.set("integrator.last_cutbacks", last_cutbacks);
    newton->save_state(record);
  }



  template <int dim>
  void
  QuasiStaticIntegrator<dim>::load_state(const CheckpointRecord &record)
  {
    dt            = record.number("integrator.dt");
    dt_older      = record.number("integrator.dt_older");
    steps         = record.count("integrator.steps");
    last_cutbacks = record.count("integrator.last_cutbacks");
    newton->load_state(record);
  }



  template <int dim>
  std::size_t
  QuasiStaticIntegrator<dim>::memory_consumption() const
  {
    std::size_t bytes = newton ? newton->memory_consumption() : 0;
    for (const auto *v : {&u, &old_solution, &older_solution})
      bytes += v->memory_consumption();
    return bytes;
  }



  template class QuasiStaticIntegrator<2>;
  template class QuasiStaticIntegrator<3>;
} // namespace sulcus

SULCUS_REGISTER_TIME_INTEGRATOR(
  sulcus::QuasiStaticIntegrator,
  "quasi-static",
  "equilibrium at every t, each step solved by Newton from the "
  "extrapolated last states, with cut-back on failure (subsections Newton "
  "and Linear solver).")
