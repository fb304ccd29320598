#include <deal.II/base/memory_consumption.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_solver.h>

#include <sulcus/solver/linear_solver.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

namespace sulcus
{
  template <int dim>
  LinearSolver<dim>::LinearSolver(const LinearSolverParameters &parameters)
      : prm(parameters)
  {
  }



  template <int dim>
  LinearSolver<dim>::~LinearSolver()
  {
    // ML keeps a pointer into the null-space vectors: release it first.
    amg.clear();
  }



  template <int dim>
  void
  LinearSolver<dim>::setup(const DoFHandler<dim> &dof_handler,
                           const Mapping<dim>    &mapping)
  {
    const auto &fe = dof_handler.get_fe();
    higher_order   = fe.degree > 1;
    n_dofs         = dof_handler.n_dofs();
    owned          = dof_handler.locally_owned_dofs();

    const unsigned int n_modes = dim == 2 ? 3 : 6;
    modes.assign(n_modes, std::vector<double>(owned.n_elements(), 0.));

    const Quadrature<dim> support(fe.get_unit_support_points());
    FEValues<dim> fe_values(mapping, fe, support, update_quadrature_points);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          if (owned.is_element(dofs[i]))
          {
            const unsigned int c   = fe.system_to_component_index(i).first;
            const auto         pos = owned.index_within_set(dofs[i]);
            const Point<dim>  &x   = fe_values.quadrature_point(i);
            modes[c][pos]          = 1.; // translation along c
            if (dim == 2)
              modes[2][pos] = (c == 0 ? -x[1] : x[0]);
            else
            {
              // rotations about z, x, y
              const double r[3][3]
                = {{-x[1], x[0], 0.}, {0., -x[2], x[1]}, {x[2], 0., -x[0]}};
              for (unsigned int m = 0; m < 3; ++m)
                modes[3 + m][pos] = r[m][c];
            }
          }
      }
  }



  template <int dim>
  void
  LinearSolver<dim>::build_preconditioner(
    const TrilinosWrappers::SparseMatrix &matrix)
  {
    amg.clear();
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = higher_order;
    data.smoother_sweeps       = prm.smoother_sweeps;
    data.aggregation_threshold = prm.aggregation_threshold;
    data.output_details        = false;

    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused;
    data.set_parameters(list, unused, matrix);

    const Epetra_Map &map = matrix.trilinos_matrix().DomainMap();
    null_space = std::make_unique<Epetra_MultiVector>(map, modes.size());
    for (int i = 0; i < map.NumMyElements(); ++i)
    {
      const auto pos = owned.index_within_set(map.GID(i));
      for (unsigned int m = 0; m < modes.size(); ++m)
        (*null_space)[m][i] = modes[m][pos];
    }
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", static_cast<int>(modes.size()));
    list.set("null space: vectors", null_space->Values());
    amg.initialize(matrix, list);
  }



  template <int dim>
  std::size_t
  LinearSolver<dim>::memory_consumption() const
  {
    std::size_t bytes
      = amg.memory_consumption() + MemoryConsumption::memory_consumption(modes);
    if (null_space)
      bytes
        += sizeof(double) * null_space->MyLength() * null_space->NumVectors();
    return bytes;
  }



  template <int dim>
  typename LinearSolver<dim>::Result
  LinearSolver<dim>::solve(const TrilinosWrappers::SparseMatrix &matrix,
                           TrilinosWrappers::MPI::Vector        &x,
                           const TrilinosWrappers::MPI::Vector  &rhs,
                           const double                          tolerance,
                           const bool                            definite)
  {
    Result     result;
    const bool direct = prm.type == LinearSolverParameters::Type::direct
                        || (prm.type == LinearSolverParameters::Type::automatic
                            && n_dofs <= prm.direct_threshold);
    if (direct)
    {
      SolverControl                  control(1, 0., false, false);
      TrilinosWrappers::SolverDirect solver(
        control,
        TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
      solver.solve(matrix, x, rhs);
      result.method     = "direct";
      result.iterations = 1;
      return result;
    }

    build_preconditioner(matrix);
    const double target = tolerance * rhs.l2_norm();
    if (prm.type != LinearSolverParameters::Type::gmres)
    {
      SolverControl control(prm.max_iterations, target, false, false);
      SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
      // CG's step length α = r·z / p·Ap is negative exactly when p is a
      // direction of negative curvature (the AMG preconditioner is SPD).
      bool negative_curvature = false;
      if (definite)
      {
        cg.connect_coefficients_slot(
          [&](const double alpha, const double)
          {
            if (!(alpha > 0.))
              negative_curvature = true;
          });
        cg.connect(
          [&](const unsigned int,
              const double,
              const TrilinosWrappers::MPI::Vector &)
          {
            return negative_curvature ? SolverControl::failure
                                      : SolverControl::success;
          });
      }
      try
      {
        x = 0.;
        cg.solve(matrix, x, rhs, amg);
        result.method     = "cg";
        result.iterations = control.last_step();
        return result;
      }
      catch (const SolverControl::NoConvergence &)
      {
        result.iterations = control.last_step();
        if (definite)
          throw;
      }
    }
    SolverControl control(prm.max_iterations, target, false, false);
    SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
      control, SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(100));
    x = 0.;
    gmres.solve(matrix, x, rhs, amg);
    result.method = result.iterations > 0 ? "cg>gmres" : "gmres";
    result.iterations += control.last_step();
    return result;
  }



  template class LinearSolver<2>;
  template class LinearSolver<3>;
} // namespace sulcus
