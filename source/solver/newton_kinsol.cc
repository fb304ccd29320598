// The Newton solve of one step by SUNDIALS KINSOL instead of sulcus' own
// loop (Newton/Globalisation = kinsol), on the same residual, tangent,
// linear solver and det F check, so that the two can be measured against
// each other. Everything else of the step (extrapolated guess, cut-back,
// statistics) is shared with the other globalisations.
#include <deal.II/base/mpi.h>
#include <deal.II/sundials/kinsol.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/solver/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sulcus
{
  template <int dim>
  NewtonResult
  NewtonSolver<dim>::kinsol_solve(TrilinosWrappers::MPI::Vector &solution,
                                  const Assembly                &start,
                                  const double                   tolerance)
  {
    using VectorType = TrilinosWrappers::MPI::Vector;
    NewtonResult result;

    // KINSOL stops on the max norm of R; |R|_2 <= sqrt(N) |R|_inf, so this
    // guarantees the 2-norm tolerance of the other globalisations (stricter
    // by sqrt(N): in Newton's quadratic phase about one more iteration).
    const double n_dofs = static_cast<double>(disc.dof_handler.n_dofs());
    using Data          = SUNDIALS::KINSOL<VectorType>::AdditionalData;
    Data data(prm.line_search ? Data::linesearch : Data::newton,
              prm.max_iterations,
              tolerance / std::sqrt(n_dofs),
              /*step_tolerance=*/1e-14,
              /*no_init_setup=*/false,
              prm.kinsol_setup_interval);
    SUNDIALS::KINSOL<VectorType> kinsol(data, disc.comm);

    kinsol.reinit_vector = [&](VectorType &v) { disc.reinit_owned(v); };

    // A trial state with det F <= 0 (reduced over all ranks in assemble())
    // is a recoverable failure: KINSOL shortens its step.
    kinsol.residual = [&](const VectorType &u, VectorType &f) -> int
    {
      const Assembly a = assemble(u, false);
      if (!a.valid)
        return 1;
      f = residual;
      return 0;
    };

    kinsol.setup_jacobian = [&](const VectorType &u, const VectorType &) -> int
    {
      const Assembly a = assemble(u, true);
      return a.valid ? 0 : 1;
    };

    // KINSOL asks for J dst = rhs with rhs = -R; the tolerance it passes is
    // absolute (its own forcing term times |R|).
    kinsol.solve_with_jacobian
      = [&](const VectorType &rhs, VectorType &dst, const double tol) -> int
    {
      const double norm    = rhs.l2_norm();
      double       forcing = linear_prm.tolerance;
      if (linear_prm.eisenstat_walker && norm > 0.)
        forcing = std::clamp(tol / norm, 1e-10, linear_prm.tolerance);
      try
      {
        TimerOutput::Scope scope(timer, "linear solve");
        dst          = 0.;
        const auto r = linear_solver->solve(tangent, dst, rhs, forcing);
        result.linear_iterations += r.iterations;
      }
      catch (const std::exception &)
      {
        return 1;
      }
      disc.constraints.distribute(dst);
      return 0;
    };

    // deal.II 9.4 checks KINSOL's return flag only in debug builds: whether
    // the step converged is decided below from |R| itself.
    VectorType u = solution;
    try
    {
      result.iterations = kinsol.solve(u);
    }
    catch (const std::exception &)
    {
      result.failure = "KINSOL failed";
      return result;
    }

    const Assembly a = assemble(u, false);
    if (a.valid && a.residual_norm <= tolerance)
    {
      solution         = u;
      result.converged = true;
      result.state     = a;
      return result;
    }
    std::ostringstream s;
    if (a.valid)
      s << "KINSOL did not converge in " << result.iterations
        << " iterations (|R| = " << a.residual_norm << " from "
        << start.residual_norm << ", tolerance " << tolerance << ")";
    else
      s << "KINSOL stopped at a state with det F <= 0";
    result.failure = s.str();
    return result;
  }



  template NewtonResult
  NewtonSolver<2>::kinsol_solve(TrilinosWrappers::MPI::Vector &,
                                const Assembly &,
                                double);
  template NewtonResult
  NewtonSolver<3>::kinsol_solve(TrilinosWrappers::MPI::Vector &,
                                const Assembly &,
                                double);
} // namespace sulcus
