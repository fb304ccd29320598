// The nonlinear solve of one step of GrowthProblem: assembly of the
// residual, tangent and incremental potential, Newton with the residual or
// the energy globalisation, the mass matrix of the tangent shift, and the
// support reactions of a converged state. The time loop, the mesh and the
// output are in growth_problem.cc.
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/solver/growth_problem.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sulcus
{
  template <int dim>
  typename GrowthProblem<dim>::Assembly
  GrowthProblem<dim>::assemble(const TrilinosWrappers::MPI::Vector &u,
                               const bool                           with_matrix)
  {
    TimerOutput::Scope scope(timer,
                             with_matrix ? "assemble tangent"
                                         : "assemble residual");
    ghosted = u;
    if (with_matrix)
      tangent = 0.;
    residual = 0.;

    const double eta
      = prm.steps.viscosity > 0. && dt > 0. ? prm.steps.viscosity / dt : 0.;
    const bool forced = manufactured.enabled;
    // Values of u enter the viscous force and the body-force potential.
    const bool  with_values = eta > 0. || forced;
    UpdateFlags flags       = update_gradients | update_JxW_values;
    if (with_values)
      flags |= update_values;
    FEValues<dim>                    fe_values(mapping, fe, quadrature, flags);
    const unsigned int               n  = fe.n_dofs_per_cell();
    const unsigned int               nq = quadrature.size();
    const double                     h  = growth.current_thickness();
    const FEValuesExtractors::Vector disp(0);

    FullMatrix<double>                   cell_matrix(n, n);
    Vector<double>                       cell_rhs(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<Tensor<2, dim>>          grads(nq);
    std::vector<Tensor<1, dim>>          values(nq), old_values(nq);
    std::vector<unsigned int>            comp(n);
    for (unsigned int i = 0; i < n; ++i)
      comp[i] = fe.system_to_component_index(i).first;
    std::vector<Tensor<1, dim>> grad_N(n);
    std::vector<double>         N(n);
    MaterialResponse<dim>       response;

    Assembly result;
    result.min_J = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned() || !result.valid)
        continue;
      fe_values.reinit(cell);
      fe_values[disp].get_function_gradients(ghosted, grads);
      if (with_values)
        fe_values[disp].get_function_values(ghosted, values);
      if (eta > 0.)
        fe_values[disp].get_function_values(ghosted_old, old_values);
      cell_matrix = 0.;
      cell_rhs    = 0.;
      for (unsigned int q = 0; q < nq && result.valid; ++q)
      {
        const Tensor<2, dim> F = deformation_gradient(grads[q]);
        result.min_J           = std::min(result.min_J, determinant(F));
        const auto  &gp = growth_points[cell->active_cell_index() * nq + q];
        const double mu = prm.profile.shear_modulus(gp.distance, h);
        if (!NeoHookeanGrowth<dim>::evaluate(
              F,
              growth_tensors[cell->active_cell_index() * nq + q],
              mu,
              prm.profile.bulk_ratio * mu,
              with_matrix,
              response))
        {
          result.valid = false;
          break;
        }
        const double JxW = fe_values.JxW(q);
        result.energy += response.energy * JxW;
        result.potential += response.energy * JxW;
        if (eta > 0.)
          result.potential
            += 0.5 * eta * (values[q] - old_values[q]).norm_square() * JxW;
        if (forced)
          result.potential -= body_forces[cell->active_cell_index() * nq + q]
                              * values[q] * JxW;
        for (unsigned int i = 0; i < n; ++i)
        {
          grad_N[i] = fe_values.shape_grad_component(i, q, comp[i]);
          if (with_values)
            N[i] = fe_values.shape_value_component(i, q, comp[i]);
        }
        for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int ci = comp[i];
          cell_rhs(i) += (response.P[ci] * grad_N[i]) * JxW;
          if (eta > 0.)
            cell_rhs(i)
              += eta * (values[q][ci] - old_values[q][ci]) * N[i] * JxW;
          if (forced)
            cell_rhs(i) -= body_forces[cell->active_cell_index() * nq + q][ci]
                           * N[i] * JxW;
          if (!with_matrix)
            continue;
          // C[ci][J][cj][L] gN_i[J]: contract once per i.
          Tensor<2, dim> row;
          for (unsigned int J = 0; J < dim; ++J)
            row += grad_N[i][J] * response.dP_dF[ci][J];
          for (unsigned int j = 0; j < n; ++j)
          {
            double k = row[comp[j]] * grad_N[j];
            if (eta > 0. && comp[j] == ci)
              k += eta * N[i] * N[j];
            cell_matrix(i, j) += k * JxW;
          }
        }
      }
      if (!result.valid)
        break;
      cell->get_dof_indices(dofs);
      if (unconstrained_residual != nullptr)
        unconstrained_residual->add(dofs, cell_rhs);
      if (with_matrix)
        constraints.distribute_local_to_global(
          cell_matrix, cell_rhs, dofs, tangent, residual);
      else
        constraints.distribute_local_to_global(cell_rhs, dofs, residual);
    }
    if (with_matrix)
      tangent.compress(VectorOperation::add);
    residual.compress(VectorOperation::add);
    if (unconstrained_residual != nullptr)
      unconstrained_residual->compress(VectorOperation::add);

    // Every rank learns whether any rank met det A <= 0.
    result.valid     = Utilities::MPI::min(result.valid ? 1 : 0, comm) == 1;
    result.energy    = Utilities::MPI::sum(result.energy, comm);
    result.potential = Utilities::MPI::sum(result.potential, comm);
    result.min_J     = Utilities::MPI::min(result.min_J, comm);
    result.residual_norm
      = result.valid ? residual.l2_norm() : std::numeric_limits<double>::max();
    if (!std::isfinite(result.residual_norm))
      result.valid = false;
    return result;
  }



  template <int dim>
  void
  GrowthProblem<dim>::apply_manufactured_boundary_values(const double t)
  {
    manufactured.set_time(t);
    std::map<types::global_dof_index, double> values;
    VectorTools::interpolate_boundary_values(
      mapping, dof_handler, BoundaryId::outer, manufactured, values);
    for (const auto &[dof, value] : values)
      if (owned_dofs.is_element(dof))
        solution(dof) = value;
    solution.compress(VectorOperation::insert);
  }



  template <int dim>
  typename GrowthProblem<dim>::NewtonResult
  GrowthProblem<dim>::solve_step(const double t)
  {
    NewtonResult result;
    set_time(t);
    if (manufactured.enabled)
      apply_manufactured_boundary_values(t);

    Assembly a = assemble(solution, true);
    if (!a.valid)
    {
      // The extrapolated guess is inverted somewhere: start from the last
      // state instead.
      solution = old_solution;
      if (manufactured.enabled)
        apply_manufactured_boundary_values(t);
      a = assemble(solution, true);
      if (!a.valid)
      {
        result.failure = "det F <= 0 at the start of the step";
        return result;
      }
    }
    const double scale = prm.newton.absolute_tolerance * prm.profile.mu_gray
                         * std::pow(scene.length_scale(), dim - 1);
    const double tolerance
      = std::max(scale, prm.newton.relative_tolerance * a.residual_norm);
    if (prm.newton.globalisation == NewtonParameters::Globalisation::kinsol)
      return kinsol_solve(a, tolerance);
    double previous_norm = a.residual_norm;

    TrilinosWrappers::MPI::Vector update(owned_dofs, comm);
    TrilinosWrappers::MPI::Vector trial(owned_dofs, comm);
    for (unsigned int it = 0;; ++it)
    {
      if (a.residual_norm <= tolerance)
      {
        result.converged  = true;
        result.iterations = it;
        last_energy       = a.energy;
        last_min_J        = a.min_J;
        return result;
      }
      // A descent that has reached the quadratic phase (unshifted, |R|
      // falling tenfold per iteration) is a few iterations from
      // convergence: with the energy globalisation it may finish, up to
      // twice the limit, instead of throwing the whole descent away.
      const bool finishing
        = prm.newton.globalisation == NewtonParameters::Globalisation::energy
          && newton_shift == 0. && it > 0
          && a.residual_norm < 0.1 * previous_norm
          && it < 2 * prm.newton.max_iterations;
      if (it >= prm.newton.max_iterations && !finishing)
      {
        std::ostringstream s;
        s << "Newton did not converge in " << it
          << " iterations (|R| = " << a.residual_norm << ", tolerance "
          << tolerance << ")";
        result.failure = s.str();
        return result;
      }

      // Eisenstat–Walker choice 2 for the inner tolerance.
      double forcing = prm.linear.tolerance;
      if (prm.linear.eisenstat_walker && it > 0)
        forcing = std::min(
          forcing,
          std::max(0.9 * std::pow(a.residual_norm / previous_norm, 2), 1e-10));
      previous_norm = a.residual_norm;
      if (prm.newton.globalisation == NewtonParameters::Globalisation::energy)
      {
        const double norm0 = a.residual_norm;
        result.failure     = energy_update(a, forcing, update, trial, result);
        if (prm.newton.verbose)
          pcout << "    newton " << it << ": |R| = " << norm0 << " -> "
                << (result.failure.empty() ? a.residual_norm : -1.)
                << " (shift " << newton_shift << ", tol " << tolerance << ")"
                << std::endl;
        if (!result.failure.empty())
          return result;
        result.iterations = it + 1;
        continue;
      }
      try
      {
        TimerOutput::Scope scope(timer, "linear solve");
        update       = 0.;
        const auto r = linear_solver->solve(tangent, update, residual, forcing);
        result.linear_iterations += r.iterations;
      }
      catch (const std::exception &e)
      {
        result.failure = "linear solver failed";
        return result;
      }
      constraints.distribute(update);

      // Backtracking line search on |R|: u ← u - α du.
      double       alpha    = 1.;
      bool         accepted = false;
      const double norm0    = a.residual_norm;
      for (unsigned int ls = 0; ls <= prm.newton.max_line_search; ++ls)
      {
        trial = solution;
        trial.add(-alpha, update);
        const Assembly b = assemble(trial, ls == 0);
        if (b.valid
            && (!prm.newton.line_search
                || b.residual_norm < (1. - 1e-4 * alpha) * norm0))
        {
          solution = trial;
          a        = (ls == 0) ? b : assemble(solution, true);
          accepted = true;
          break;
        }
        if (!prm.newton.line_search && !b.valid)
          break;
        alpha *= 0.5;
      }
      if (prm.newton.verbose)
        pcout << "    newton " << it << ": |R| = " << norm0 << " -> "
              << (accepted ? a.residual_norm : -1.) << " (alpha " << alpha
              << ", tol " << tolerance << ")" << std::endl;
      if (!accepted)
      {
        result.failure
          = "line search found no admissible decrease (det F <= 0 or |R| "
            "growing)";
        return result;
      }
      result.iterations = it + 1;
    }
  }



  template <int dim>
  std::string
  GrowthProblem<dim>::energy_update(Assembly                      &a,
                                    const double                   forcing,
                                    TrilinosWrappers::MPI::Vector &update,
                                    TrilinosWrappers::MPI::Vector &trial,
                                    NewtonResult                  &result)
  {
    if (minimum_shift == 0.)
    {
      // λ is measured against the ratio of the diagonals of K and M, so
      // that its range does not depend on units or mesh size.
      double sums[2] = {0., 0.};
      for (const auto i : owned_dofs)
      {
        sums[0] += std::abs(tangent.diag_element(i));
        sums[1] += mass.diag_element(i);
      }
      Utilities::MPI::sum(sums, comm, sums);
      minimum_shift = 1e-4 * sums[0] / sums[1];
    }
    double applied = 0.;
    for (unsigned int attempt = 0; attempt <= prm.newton.max_shifts; ++attempt)
    {
      if (attempt > 0)
      {
        // The last trial overwrote tangent and residual: back to `solution`.
        a            = assemble(solution, true);
        applied      = 0.;
        newton_shift = std::max(10. * newton_shift, minimum_shift);
      }
      if (newton_shift > applied)
      {
        tangent.add(newton_shift - applied, mass);
        applied = newton_shift;
      }
      double descent = -1.;
      try
      {
        TimerOutput::Scope scope(timer, "linear solve");
        update = 0.;
        const auto r
          = linear_solver->solve(tangent, update, residual, forcing, true);
        result.linear_iterations += r.iterations;
        constraints.distribute(update);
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
      for (unsigned int ls = 0; ls <= prm.newton.max_line_search; ++ls)
      {
        trial = solution;
        trial.add(-alpha, update);
        // A full unshifted step is usually accepted: assemble its tangent
        // with it. Shifted steps are rejected often enough that the
        // tangent is assembled only once one is accepted.
        const bool     with_matrix = ls == 0 && newton_shift == 0.;
        const Assembly b           = assemble(trial, with_matrix);
        // Near convergence the decrease of Π is below its round-off; there
        // the residual decides, as in the residual globalisation.
        const double roundoff = 1e-12 * (std::abs(pi0) + std::abs(a.energy));
        const bool   decrease = b.potential <= pi0 - 1e-4 * alpha * descent
                              || (std::abs(b.potential - pi0) <= roundoff
                                  && b.residual_norm < norm0);
        if (b.valid && decrease)
        {
          solution = trial;
          a        = with_matrix ? b : assemble(solution, true);
          // A full step: the shift was not needed this time.
          if (ls == 0)
            newton_shift
              = newton_shift / 10. < minimum_shift ? 0. : newton_shift / 10.;
          return std::string();
        }
        alpha *= 0.5;
      }
    }
    std::ostringstream s;
    s << "no descent of the incremental potential even with the tangent "
         "shifted by "
      << newton_shift << " M (det F <= 0 or an unstable state)";
    return s.str();
  }



  template <int dim>
  double
  GrowthProblem<dim>::support_reaction()
  {
    TrilinosWrappers::MPI::Vector raw(owned_dofs, comm);
    unconstrained_residual = &raw;
    const Assembly a       = assemble(solution, false);
    unconstrained_residual = nullptr;
    double largest         = 0.;
    if (a.valid)
      for (const auto i : support_dofs)
        largest = std::max(largest, std::abs(raw(i)));
    return Utilities::MPI::max(largest, comm);
  }



  template <int dim>
  void
  GrowthProblem<dim>::assemble_mass_matrix()
  {
    mass = 0.;
    FEValues<dim>                        fe_values(mapping,
                            fe,
                            quadrature,
                            update_values | update_JxW_values);
    const unsigned int                   n = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_matrix(n, n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell_matrix = 0.;
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int ci = fe.system_to_component_index(i).first;
            for (unsigned int j = 0; j < n; ++j)
              if (fe.system_to_component_index(j).first == ci)
                cell_matrix(i, j) += fe_values.shape_value(i, q)
                                     * fe_values.shape_value(j, q)
                                     * fe_values.JxW(q);
          }
        cell->get_dof_indices(dofs);
        constraints.distribute_local_to_global(cell_matrix, dofs, mass);
      }
    mass.compress(VectorOperation::add);
    minimum_shift = 0.;
  }


#define SULCUS_INSTANTIATE(dim)                                             \
  template GrowthProblem<dim>::Assembly GrowthProblem<dim>::assemble(       \
    const TrilinosWrappers::MPI::Vector &, bool);                           \
  template void GrowthProblem<dim>::apply_manufactured_boundary_values(     \
    double);                                                                \
  template GrowthProblem<dim>::NewtonResult GrowthProblem<dim>::solve_step( \
    double);                                                                \
  template std::string GrowthProblem<dim>::energy_update(                   \
    Assembly &,                                                             \
    double,                                                                 \
    TrilinosWrappers::MPI::Vector &,                                        \
    TrilinosWrappers::MPI::Vector &,                                        \
    NewtonResult &);                                                        \
  template double GrowthProblem<dim>::support_reaction();                   \
  template void   GrowthProblem<dim>::assemble_mass_matrix();

  SULCUS_INSTANTIATE(2)
  SULCUS_INSTANTIATE(3)
#undef SULCUS_INSTANTIATE
} // namespace sulcus
