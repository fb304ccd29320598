// Newton's method for the equilibrium of one step: the residual and the
// energy globalisations (the KINSOL one is in newton_kinsol.cc).
#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/solver/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sulcus
{
  template <int dim>
  NewtonSolver<dim>::NewtonSolver(const NewtonParameters       &newton,
                                  const LinearSolverParameters &linear,
                                  const Discretisation<dim>    &discretisation,
                                  Model<dim>                   &model,
                                  TimerOutput                  &timer,
                                  const ConditionalOStream     &pcout)
      : prm(newton)
      , linear_prm(linear)
      , disc(discretisation)
      , model(model)
      , timer(timer)
      , pcout(pcout)
  {
  }



  template <int dim>
  NewtonSolver<dim>::~NewtonSolver()
  {
    // The linear solver holds ML objects tied to the matrix.
    linear_solver.reset();
  }



  template <int dim>
  void
  NewtonSolver<dim>::reinit()
  {
    TimerOutput::Scope                scope(timer, "setup");
    TrilinosWrappers::SparsityPattern sparsity;
    model.make_sparsity_pattern(sparsity);
    linear_solver.reset();
    tangent.reinit(sparsity);
    if (prm.globalisation == NewtonParameters::Globalisation::energy)
    {
      // The mass diagonal sets the scale of the shift; the tangent's storage
      // holds M for as long as it takes to read it.
      model.add_mass_matrix(tangent, 1.);
      mass_diagonal = 0.;
      for (const auto i : disc.owned_dofs)
        mass_diagonal += tangent.diag_element(i);
      mass_diagonal = Utilities::MPI::sum(mass_diagonal, disc.comm);
      tangent       = 0.;
      minimum_shift = 0.;
    }
    for (auto *v : {&residual, &update, &trial})
      disc.reinit_owned(*v);
    linear_solver = std::make_unique<LinearSolver<dim>>(linear_prm);
    linear_solver->setup(disc.dof_handler, disc.mapping);
  }



  template <int dim>
  void
  NewtonSolver<dim>::set_residual_scale(const double scale)
  {
    residual_scale = scale;
  }



  template <int dim>
  void
  NewtonSolver<dim>::save_state(CheckpointRecord &record) const
  {
    record.set("newton.shift", shift);
  }



  template <int dim>
  void
  NewtonSolver<dim>::load_state(const CheckpointRecord &record)
  {
    shift = record.number("newton.shift");
  }



  template <int dim>
  std::size_t
  NewtonSolver<dim>::memory_consumption() const
  {
    std::size_t bytes = tangent.memory_consumption();
    for (const auto *v : {&residual, &update, &trial})
      bytes += v->memory_consumption();
    return bytes + (linear_solver ? linear_solver->memory_consumption() : 0);
  }



  template <int dim>
  Assembly
  NewtonSolver<dim>::assemble(const TrilinosWrappers::MPI::Vector &u,
                              const bool                           with_matrix)
  {
    return model.assemble(u, residual, with_matrix ? &tangent : nullptr);
  }



  template <int dim>
  NewtonResult
  NewtonSolver<dim>::solve(TrilinosWrappers::MPI::Vector &u,
                           const Assembly                &start)
  {
    const double tolerance
      = std::max(prm.absolute_tolerance * residual_scale,
                 prm.relative_tolerance * start.residual_norm);
    if (prm.globalisation == NewtonParameters::Globalisation::kinsol)
      return kinsol_solve(u, start, tolerance);

    NewtonResult result;
    Assembly     a             = start;
    double       previous_norm = a.residual_norm;
    const bool   energy
      = prm.globalisation == NewtonParameters::Globalisation::energy;
    for (unsigned int it = 0;; ++it)
    {
      if (a.residual_norm <= tolerance)
      {
        result.converged  = true;
        result.iterations = it;
        result.state      = a;
        return result;
      }
      // A descent that has reached the quadratic phase (unshifted, |R|
      // falling tenfold per iteration) is a few iterations from
      // convergence: with the energy globalisation it may finish, up to
      // twice the limit, instead of throwing the whole descent away.
      const bool finishing = energy && shift == 0. && it > 0
                             && a.residual_norm < 0.1 * previous_norm
                             && it < 2 * prm.max_iterations;
      if (it >= prm.max_iterations && !finishing)
      {
        std::ostringstream s;
        s << "Newton did not converge in " << it
          << " iterations (|R| = " << a.residual_norm << ", tolerance "
          << tolerance << ")";
        result.failure = s.str();
        if (energy && prm.verbose)
          report_derivatives(u);
        return result;
      }

      // Eisenstat–Walker choice 2 for the inner tolerance.
      double forcing = linear_prm.tolerance;
      if (linear_prm.eisenstat_walker && it > 0)
        forcing = std::min(
          forcing,
          std::max(0.9 * std::pow(a.residual_norm / previous_norm, 2), 1e-10));
      previous_norm      = a.residual_norm;
      const double norm0 = a.residual_norm;
      result.failure
        = energy ? energy_update(u, a, forcing, result)
                 : residual_update(u, a, forcing, tolerance, it, result);
      if (energy && prm.verbose)
        pcout << "    newton " << it << ": |R| = " << norm0 << " -> "
              << (result.failure.empty() ? a.residual_norm : -1.) << " (shift "
              << shift << ", alpha " << accepted_alpha << ", refused "
              << refused_trials << " (" << crossing_trials << " crossing), tol "
              << tolerance << ")" << std::endl;
      if (!result.failure.empty())
        return result;
      result.iterations = it + 1;
    }
  }



  template <int dim>
  std::string
  NewtonSolver<dim>::residual_update(TrilinosWrappers::MPI::Vector &u,
                                     Assembly                      &a,
                                     const double                   forcing,
                                     const double                   tolerance,
                                     const unsigned int             it,
                                     NewtonResult                  &result)
  {
    try
    {
      TimerOutput::Scope scope(timer, "linear solve");
      update       = 0.;
      const auto r = linear_solver->solve(tangent, update, residual, forcing);
      result.linear_iterations += r.iterations;
    }
    catch (const std::exception &)
    {
      return "linear solver failed";
    }
    disc.constraints.distribute(update);

    // Backtracking line search on |R|: u ← u - α du.
    double       alpha    = 1.;
    bool         accepted = false;
    const double norm0    = a.residual_norm;
    Assembly     last_trial;
    for (unsigned int ls = 0; ls <= prm.max_line_search; ++ls)
    {
      trial = u;
      trial.add(-alpha, update);
      const Assembly b = assemble(trial, ls == 0);
      last_trial       = b;
      if (b.valid
          && (!prm.line_search
              || b.residual_norm < (1. - 1e-4 * alpha) * norm0))
      {
        u        = trial;
        a        = (ls == 0) ? b : assemble(u, true);
        accepted = true;
        break;
      }
      if (!prm.line_search && !b.valid)
        break;
      alpha *= 0.5;
    }
    if (prm.verbose)
      pcout << "    newton " << it << ": |R| = " << norm0 << " -> "
            << (accepted ? a.residual_norm : -1.) << " (alpha " << alpha
            << ", tol " << tolerance << ")" << std::endl;
    if (!accepted)
      return "line search found no admissible decrease (the last trial: "
             + (last_trial.valid ? std::string("|R| grew")
                                 : invalid_state_description(last_trial, dim))
             + ")";
    return std::string();
  }



  template <int dim>
  std::string
  NewtonSolver<dim>::energy_update(TrilinosWrappers::MPI::Vector &u,
                                   Assembly                      &a,
                                   const double                   forcing,
                                   NewtonResult                  &result)
  {
    if (minimum_shift == 0.)
    {
      // λ is measured against the ratio of the diagonals of K and M, so
      // that its range does not depend on units or mesh size.
      double stiffness_diagonal = 0.;
      for (const auto i : disc.owned_dofs)
        stiffness_diagonal += std::abs(tangent.diag_element(i));
      minimum_shift = 1e-4 * Utilities::MPI::sum(stiffness_diagonal, disc.comm)
                      / mass_diagonal;
    }
    double applied  = 0.;
    accepted_alpha  = 0.;
    refused_trials  = 0;
    crossing_trials = 0;
    for (unsigned int attempt = 0; attempt <= prm.max_shifts; ++attempt)
    {
      if (attempt > 0)
      {
        // The last trial overwrote tangent and residual: back to u.
        a       = assemble(u, true);
        applied = 0.;
        shift   = std::max(10. * shift, minimum_shift);
        // Beyond 10¹² λ_min (10⁸ times the ratio of the diagonals of K and
        // M) the step is a vanishing multiple of the gradient, whose decrease
        // of Π is below round-off: give up, so that the step is cut, rather
        // than iterate in place.
        if (shift > 1e12 * minimum_shift)
          break;
      }
      if (shift > applied)
      {
        model.add_mass_matrix(tangent, shift - applied);
        applied = shift;
      }
      double descent = -1.;
      try
      {
        TimerOutput::Scope scope(timer, "linear solve");
        update = 0.;
        const auto r
          = linear_solver->solve(tangent, update, residual, forcing, true);
        result.linear_iterations += r.iterations;
        disc.constraints.distribute(update);
        // u <- u - α du descends iff R·du > 0.
        descent = residual * update;
      }
      catch (const SolverControl::NoConvergence &e)
      {
        // CG met negative curvature (or did not converge): raise the shift.
        result.linear_iterations += e.last_step;
      }
      catch (const std::exception &)
      {
        // The direct solver found K singular: raise the shift.
      }
      if (!(descent > 0.))
        continue;

      const double pi0   = a.potential;
      const double norm0 = a.residual_norm;
      double       alpha = 1.;
      for (unsigned int ls = 0; ls <= prm.max_line_search; ++ls)
      {
        trial = u;
        trial.add(-alpha, update);
        // A full unshifted step is usually accepted: assemble its tangent
        // with it. Shifted steps are rejected often enough that the
        // tangent is assembled only once one is accepted.
        const bool     with_matrix = ls == 0 && shift == 0.;
        const Assembly b           = assemble(trial, with_matrix);
        // Near convergence the decrease of Π is below its round-off; there
        // the residual decides, as in the residual globalisation.
        const double roundoff = 1e-12 * (std::abs(pi0) + std::abs(a.energy));
        const bool   decrease = b.potential <= pi0 - 1e-4 * alpha * descent
                              || (std::abs(b.potential - pi0) <= roundoff
                                  && b.residual_norm < norm0);
        refused_trials += b.valid ? 0 : 1;
        crossing_trials += b.crossed ? 1 : 0;
        if (b.valid && decrease)
        {
          accepted_alpha = alpha;
          u              = trial;
          a              = with_matrix ? b : assemble(u, true);
          // A full step: the shift was not needed this time.
          if (ls == 0)
            shift = shift / 10. < minimum_shift ? 0. : shift / 10.;
          return std::string();
        }
        alpha *= 0.5;
      }
    }
    if (prm.verbose)
      report_derivatives(u);
    std::ostringstream s;
    s << "no descent of the incremental potential even with the tangent "
         "shifted by "
      << shift << " M (det F <= 0 or an unstable state)";
    return s.str();
  }



  template <int dim>
  void
  NewtonSolver<dim>::report_derivatives(const TrilinosWrappers::MPI::Vector &u)
  {
    const TrilinosWrappers::MPI::Vector d = update;
    const Assembly                      a = assemble(u, true);
    const TrilinosWrappers::MPI::Vector r = residual;
    TrilinosWrappers::MPI::Vector       Kd(r), r_plus(r);
    tangent.vmult(Kd, d);
    const double slope = r * d;
    pcout << "    derivatives along the last update d (|d| = " << d.l2_norm()
          << ", R.d = " << slope << ", |Kd| = " << Kd.l2_norm()
          << ", Pi = " << a.potential << "):" << std::endl;
    for (double eps = 1.; eps >= 1e-7; eps /= 10.)
    {
      // The terms' own statistics at both states: which term jumps.
      const auto term_statistics = [&]()
      {
        std::vector<std::pair<std::string, double>> all;
        for (const auto &term : model.terms())
          for (const auto &entry : term->statistics())
            all.push_back(entry);
        return all;
      };
      trial = u;
      trial.add(eps, d);
      const Assembly plus = assemble(trial, false);
      r_plus              = residual;
      const auto at_plus  = term_statistics();
      trial.add(-2. * eps, d);
      const Assembly     minus    = assemble(trial, false);
      const auto         at_minus = term_statistics();
      std::ostringstream changed;
      for (std::size_t i = 0; i < at_plus.size(); ++i)
        if (at_plus[i].second != at_minus[i].second)
          changed << ' ' << at_plus[i].first << ' ' << at_minus[i].second
                  << " -> " << at_plus[i].second;
      r_plus -= residual;
      r_plus /= 2. * eps;
      r_plus -= Kd;
      pcout << "      eps " << eps << ": (Pi(+) - Pi(-)) / 2 eps = "
            << (plus.potential - minus.potential) / (2. * eps)
            << ", |dR / 2 eps - Kd| / |Kd| = "
            << r_plus.l2_norm() / Kd.l2_norm()
            << (plus.valid && minus.valid ? "" : " (a state not valid)")
            << (plus.crossed || minus.crossed ? " (a crossing)" : "")
            << "; from - to +:" << changed.str() << std::endl;
    }
    assemble(u, true);
  }



  template class NewtonSolver<2>;
  template class NewtonSolver<3>;
} // namespace sulcus
