#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/base/mpi_gather.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/physics/neo_hookean_growth.h>

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

namespace sulcus
{
  std::string
  invalid_state_description(const Assembly &a, const unsigned int dim)
  {
    const auto place = [dim](const Point<3> &p)
    {
      std::ostringstream s;
      s << "(";
      for (unsigned int d = 0; d < dim; ++d)
        s << (d > 0 ? ", " : "") << p[d];
      return s.str() + ")";
    };
    if (a.crossed)
      return "the surface went through itself at the vertex "
             + place(a.crossed_at);
    if (!(a.min_J <= 0.))
      return "a non-finite force";
    std::ostringstream s;
    s << "det F = " << a.min_J << " <= 0 in the cell at " << place(a.min_J_at);
    return s.str();
  }



  template <int dim>
  Model<dim>::Model(ParameterHandler      &prm,
                    const CorticalProfile &profile,
                    const Scene<dim>      &scene,
                    TimerOutput           &timer)
      : profile_(profile)
      , timer(timer)
      , scene(&scene)
  {
    growth_.parse_parameters(prm);
    // The mask files are checked now, before anything is built or grown.
    vertex_mask.read(growth_, scene);
    manufactured_.parse_parameters(prm);
    const bool whole = scene.constrains_whole_boundary();
    if (manufactured_.enabled && !whole)
      throw InputError("Manufactured solution/Enable",
                       "a manufactured solution needs Scene/Type = box");
    if (whole && !manufactured_.enabled)
      throw InputError("Scene/Type",
                       "the box scene is only for manufactured solutions "
                       "(set Manufactured solution/Enable = true)");
    for (const auto &entry : PluginList<Term<dim>>::entries())
    {
      term_list.push_back(entry.create());
      term_list.back()->parse_parameters(prm);
    }
  }



  template <int dim>
  Model<dim>::~Model() = default;



  template <int dim>
  void
  Model<dim>::use_scene(const Scene<dim> &new_scene)
  {
    scene = &new_scene;
  }



  template <int dim>
  void
  Model<dim>::initialize(const Discretisation<dim> &discretisation)
  {
    disc = &discretisation;
    vertex_mask.place(*scene);
    access = std::make_unique<ModelAccess<dim>>(ModelAccess<dim>{
      discretisation, points_, profile_, growth_, manufactured_, *scene});
    std::vector<std::unique_ptr<Term<dim>>> enabled;
    for (auto &term : term_list)
    {
      term->initialize(*access);
      if (term->enabled())
        enabled.push_back(std::move(term));
    }
    term_list = std::move(enabled);
  }



  template <int dim>
  void
  Model<dim>::reinit(const bool mesh_changed)
  {
    if (mesh_changed)
    {
      TimerOutput::Scope scope(timer, "distance to surface");
      points_.reinit(disc->dof_handler,
                     disc->mapping,
                     disc->quadrature,
                     disc->distance,
                     growth_,
                     &vertex_mask);
      force.clear();
    }
    // Built here rather than by the first matrix-free pass, so that the
    // transient of its set-up (about 0.7 kB per cell beyond what it keeps)
    // comes before the time integrator's vectors exist, which then reuse
    // the memory it freed (doc/benchmarks.md, "Memory per cell").
    if (matrix_free && !force.ready() && point_stresses_only())
    {
      TimerOutput::Scope scope(timer, "setup");
      force.reinit(*disc, points_);
    }
    disc->reinit_ghosted(ghosted);
    disc->reinit_ghosted(ghosted_old);
    for (auto &term : term_list)
      term->reinit();
  }



  template <int dim>
  void
  Model<dim>::use_matrix_free(const bool enable)
  {
    matrix_free = enable;
    if (!enable)
      force.clear();
  }



  template <int dim>
  bool
  Model<dim>::point_stresses_only() const
  {
    return std::all_of(term_list.begin(),
                       term_list.end(),
                       [](const auto &term) {
                         return term->cell_part() != Term<dim>::CellPart::cells;
                       });
  }



  template <int dim>
  void
  Model<dim>::release_matrix_free()
  {
    force.clear();
  }



  template <int dim>
  std::size_t
  Model<dim>::matrix_free_memory_per_cell() const
  {
    return force.memory_per_cell();
  }



  template <int dim>
  void
  Model<dim>::set_time(const double t, const double dt)
  {
    t_now = t;
    growth_.set_time(t, profile_);
    points_.set_time(growth_);
    if (manufactured_.enabled)
      manufactured_.set_time(t);
    for (auto &term : term_list)
      term->set_time(t, dt);
  }



  template <int dim>
  void
  Model<dim>::set_previous_state(const TrilinosWrappers::MPI::Vector &u_old)
  {
    ghosted_old = u_old;
  }



  template <int dim>
  Assembly
  Model<dim>::assemble(const TrilinosWrappers::MPI::Vector &u,
                       TrilinosWrappers::MPI::Vector       &residual,
                       TrilinosWrappers::SparseMatrix      *tangent,
                       TrilinosWrappers::MPI::Vector       *unconstrained,
                       const TermSet                        terms)
  {
    TimerOutput::Scope scope(timer,
                             tangent != nullptr ? "assemble tangent"
                                                : "assemble residual");
    ghosted = u;
    if (tangent != nullptr)
      *tangent = 0.;
    residual = 0.;

    TermNeeds need;
    for (const auto &term : term_list)
    {
      need.values |= term->needs().values;
      need.old_values |= term->needs().old_values;
    }
    UpdateFlags flags = update_gradients | update_JxW_values;
    if (need.values || need.old_values)
      flags |= update_values;
    const FESystem<dim> &fe = disc->fe;
    FEValues<dim>        fe_values(disc->mapping, fe, disc->quadrature, flags);
    const unsigned int   n  = fe.n_dofs_per_cell();
    const unsigned int   nq = disc->quadrature.size();
    const FEValuesExtractors::Vector disp(0);

    CellState<dim> state;
    state.fe_values = &fe_values;
    state.F.resize(nq);
    state.u.resize(need.values ? nq : 0);
    state.u_old.resize(need.old_values ? nq : 0);
    state.component.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      state.component[i] = fe.system_to_component_index(i).first;
    LocalSystem local;
    local.matrix.reinit(n, n);
    local.residual.reinit(n);
    local.with_matrix = tangent != nullptr;
    std::vector<Tensor<2, dim>>          grads(nq);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<double>                  energies(term_list.size(), 0.);
    const AffineConstraints<double>     &constraints = disc->constraints;

    const AddLocal add = [&](const std::vector<types::global_dof_index> &ids,
                             const FullMatrix<double>                   &m,
                             const Vector<double>                       &r)
    {
      if (unconstrained != nullptr)
        unconstrained->add(ids, r);
      if (tangent != nullptr)
        constraints.distribute_local_to_global(m, r, ids, *tangent, residual);
      else
        constraints.distribute_local_to_global(r, ids, residual);
    };

    Assembly result;
    result.min_J = std::numeric_limits<double>::max();
    Point<dim> min_J_at, crossed_at;
    bool       crossed_here = false;
    const bool point_stresses
      = matrix_free && tangent == nullptr && unconstrained == nullptr
        && !u.has_ghost_elements() && point_stresses_only();
    if (point_stresses)
    {
      // Matrix-free: the point-stress terms at every point of the cells.
      if (!force.ready())
        force.reinit(*disc, points_);
      std::vector<unsigned int> stresses;
      for (unsigned int t = 0; t < term_list.size(); ++t)
        if (term_list[t]->cell_part() == Term<dim>::CellPart::point_stress)
          stresses.push_back(t);
      const auto law = [&](const unsigned int    first,
                           const unsigned int    n,
                           const Tensor<2, dim> *F,
                           const double         *JxW,
                           Tensor<2, dim>       *P)
      {
        for (unsigned int q = 0; q < n; ++q)
          P[q] = 0.;
        for (const unsigned int t : stresses)
          if (!term_list[t]->point_stress(first, n, F, JxW, P, energies[t]))
            return false;
        return true;
      };
      const auto sums = force.apply(u, residual, law);
      result.valid    = sums.valid;
      result.min_J    = sums.min_J;
      min_J_at        = sums.min_J_at;
    }
    else
      for (const auto &cell : disc->dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        fe_values[disp].get_function_gradients(ghosted, grads);
        if (need.values)
          fe_values[disp].get_function_values(ghosted, state.u);
        if (need.old_values)
          fe_values[disp].get_function_values(ghosted_old, state.u_old);
        for (unsigned int q = 0; q < nq; ++q)
        {
          state.F[q]     = deformation_gradient(grads[q]);
          const double J = determinant(state.F[q]);
          if (J < result.min_J)
          {
            result.min_J = J;
            min_J_at     = cell->center();
          }
        }
        state.cell        = cell;
        state.first_point = points_.index(cell->active_cell_index(), 0);
        if (local.with_matrix)
          local.matrix = 0.;
        local.residual = 0.;
        for (unsigned int k = 0; k < term_list.size() && result.valid; ++k)
          result.valid = term_list[k]->assemble_cell(state, local, energies[k]);
        if (!result.valid)
          break;
        cell->get_dof_indices(dofs);
        add(dofs, local.matrix, local.residual);
      }
    {
      // Timed apart (inside the assembly's own section) so that the share
      // of the contact search and pairs in a step can be read off.
      TimerOutput::Scope global_scope(timer, "global terms (contact)");
      for (unsigned int k = 0; k < term_list.size(); ++k)
        if ((terms == TermSet::all || !term_list[k]->bounds_its_frequency())
            && !term_list[k]->assemble_global(
              ghosted, tangent != nullptr, add, energies[k])
            && !crossed_here)
        {
          crossed_here = true;
          crossed_at   = term_list[k]->refused_at();
        }
    }
    if (tangent != nullptr)
      tangent->compress(VectorOperation::add);
    residual.compress(VectorOperation::add);
    if (unconstrained != nullptr)
      unconstrained->compress(VectorOperation::add);

    // Every rank learns whether any rank met det A <= 0.
    const MPI_Comm comm = disc->comm;
    result.crossed      = Utilities::MPI::max(crossed_here ? 1 : 0, comm) == 1;
    if (result.crossed)
    {
      // Where, from a rank that found it.
      const auto first
        = Utilities::MPI::min_max_avg(crossed_here ? 0. : 1., comm);
      broadcast_doubles(comm, &crossed_at[0], dim, first.min_index);
      for (unsigned int d = 0; d < dim; ++d)
        result.crossed_at[d] = crossed_at[d];
    }
    result.valid
      = Utilities::MPI::min(result.valid && !result.crossed ? 1 : 0, comm) == 1;
    Utilities::MPI::sum(energies, comm, energies);
    for (unsigned int k = 0; k < term_list.size(); ++k)
    {
      result.potential += energies[k];
      if (term_list[k]->is_elastic_energy())
        result.energy += energies[k];
    }
    if (result.valid)
      result.min_J = Utilities::MPI::min(result.min_J, comm);
    else
    {
      // Only a refused state's message needs the place of the smallest
      // det F: from the rank that has it.
      const auto extremes = Utilities::MPI::min_max_avg(result.min_J, comm);
      result.min_J        = extremes.min;
      broadcast_doubles(comm, &min_J_at[0], dim, extremes.min_index);
      for (unsigned int d = 0; d < dim; ++d)
        result.min_J_at[d] = min_J_at[d];
    }
    result.residual_norm
      = result.valid ? residual.l2_norm() : std::numeric_limits<double>::max();
    if (!std::isfinite(result.residual_norm))
      result.valid = false;
    return result;
  }



  template <int dim>
  void
  Model<dim>::make_sparsity_pattern(
    TrilinosWrappers::SparsityPattern &pattern) const
  {
    DynamicSparsityPattern dsp(disc->relevant_dofs);
    DoFTools::make_sparsity_pattern(disc->dof_handler,
                                    dsp,
                                    disc->constraints,
                                    false);
    for (const auto &term : term_list)
      for (const auto &dofs : term->coupled_dofs())
        disc->constraints.add_entries_local_to_global(dofs, dsp, false);
    SparsityTools::distribute_sparsity_pattern(dsp,
                                               disc->owned_dofs,
                                               disc->comm,
                                               disc->relevant_dofs);
    pattern.reinit(disc->owned_dofs, disc->owned_dofs, dsp, disc->comm);
  }



  template <int dim>
  template <typename Add>
  void
  Model<dim>::for_each_cell_mass(const Add &add) const
  {
    const FESystem<dim>                 &fe = disc->fe;
    FEValues<dim>                        fe_values(disc->mapping,
                            fe,
                            disc->quadrature,
                            update_values | update_JxW_values);
    const unsigned int                   n = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_matrix(n, n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : disc->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell_matrix = 0.;
        for (unsigned int q = 0; q < disc->quadrature.size(); ++q)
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
        add(cell, cell_matrix, dofs);
      }
  }



  template <int dim>
  void
  Model<dim>::add_mass_matrix(TrilinosWrappers::SparseMatrix &matrix,
                              const double                    factor) const
  {
    FullMatrix<double> scaled;
    for_each_cell_mass(
      [&](const auto &,
          const FullMatrix<double>                   &m,
          const std::vector<types::global_dof_index> &dofs)
      {
        scaled.copy_from(m);
        scaled *= factor;
        disc->constraints.distribute_local_to_global(scaled, dofs, matrix);
      });
    matrix.compress(VectorOperation::add);
  }



  template <int dim>
  void
  Model<dim>::assemble_lumped_mass(
    TrilinosWrappers::MPI::Vector                              &mass,
    const std::function<double(
      const typename DoFHandler<dim>::active_cell_iterator &)> &density) const
  {
    // Row sums, condensed like a load: the constraints interpolate with a
    // partition of unity, so this is also the row sum of the condensed
    // mass matrix.
    mass = 0.;
    Vector<double> row_sums;
    for_each_cell_mass(
      [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
          const FullMatrix<double>                             &m,
          const std::vector<types::global_dof_index>           &dofs)
      {
        const double rho = density ? density(cell) : 1.;
        row_sums.reinit(m.m());
        for (unsigned int i = 0; i < m.m(); ++i)
          for (unsigned int j = 0; j < m.n(); ++j)
            row_sums(i) += rho * m(i, j);
        disc->constraints.distribute_local_to_global(row_sums, dofs, mass);
      });
    mass.compress(VectorOperation::add);
  }



  template <int dim>
  void
  Model<dim>::apply_boundary_values(const double                   t,
                                    TrilinosWrappers::MPI::Vector &u)
  {
    if (!manufactured_.enabled)
      return;
    manufactured_.set_time(t);
    std::map<types::global_dof_index, double> values;
    VectorTools::interpolate_boundary_values(disc->mapping,
                                             disc->dof_handler,
                                             BoundaryId::outer,
                                             manufactured_,
                                             values);
    for (const auto &[dof, value] : values)
      if (disc->owned_dofs.is_element(dof))
        u(dof) = value;
    u.compress(VectorOperation::insert);
  }



  template <int dim>
  void
  Model<dim>::prepare_step(const TrilinosWrappers::MPI::Vector &u,
                           const TrilinosWrappers::MPI::Vector *end)
  {
    TimerOutput::Scope scope(timer, "global terms (contact)");
    for (auto &term : term_list)
      term->prepare_step(u, end);
  }



  template <int dim>
  bool
  Model<dim>::state_covered(const TrilinosWrappers::MPI::Vector &u)
  {
    TimerOutput::Scope scope(timer, "global terms (contact)");
    bool               covered = true;
    for (auto &term : term_list)
      covered = term->state_covered(u) && covered;
    return covered;
  }



  template <int dim>
  bool
  Model<dim>::couplings_changed() const
  {
    for (const auto &term : term_list)
      if (term->couplings_changed())
        return true;
    return false;
  }



  template <int dim>
  bool
  Model<dim>::has_term(const std::string &name) const
  {
    for (const auto &term : term_list)
      if (term->name() == name)
        return true;
    return false;
  }



  template <int dim>
  void
  Model<dim>::step_accepted(const TrilinosWrappers::MPI::Vector &u,
                            const double                         dt)
  {
    ghosted = u;
    for (auto &term : term_list)
      term->step_accepted(ghosted, ghosted_old, dt);
  }



  template <int dim>
  double
  Model<dim>::frequency_bound(const TrilinosWrappers::MPI::Vector &mass) const
  {
    double bound = 0.;
    for (const auto &term : term_list)
      bound = std::max(bound, term->frequency_bound(mass));
    return Utilities::MPI::max(bound, disc->comm);
  }



  template <int dim>
  double
  Model<dim>::raise_mass(TrilinosWrappers::MPI::Vector &mass,
                         const double                   omega_square) const
  {
    double bound = 0.;
    for (const auto &term : term_list)
      bound = std::max(bound, term->raise_mass(mass, omega_square));
    return Utilities::MPI::max(bound, disc->comm);
  }



  template <int dim>
  double
  Model<dim>::dissipated_energy() const
  {
    double sum = 0.;
    for (const auto &term : term_list)
      sum += term->dissipated_energy();
    return sum;
  }



  template <int dim>
  void
  Model<dim>::save_state(CheckpointRecord &record) const
  {
    for (const auto &term : term_list)
      term->save_state(record, "term." + term->name() + ".");
  }



  template <int dim>
  void
  Model<dim>::load_state(const CheckpointRecord &record)
  {
    for (const auto &term : term_list)
      term->load_state(record, "term." + term->name() + ".");
  }



  template <int dim>
  void
  Model<dim>::keep_law_of(const Model<dim> &previous)
  {
    for (const auto &term : term_list)
      for (const auto &old : previous.term_list)
        if (old->name() == term->name())
          term->keep_law_of(*old);
  }



  template <int dim>
  const std::vector<std::unique_ptr<Term<dim>>> &
  Model<dim>::terms() const
  {
    return term_list;
  }



  template <int dim>
  const CorticalProfile &
  Model<dim>::profile() const
  {
    return profile_;
  }



  template <int dim>
  const GrowthLaw<dim> &
  Model<dim>::growth() const
  {
    return growth_;
  }



  template <int dim>
  const ManufacturedSolution<dim> &
  Model<dim>::manufactured() const
  {
    return manufactured_;
  }



  template <int dim>
  ManufacturedSolution<dim> &
  Model<dim>::manufactured()
  {
    return manufactured_;
  }



  template <int dim>
  const MaterialPoints<dim> &
  Model<dim>::points() const
  {
    return points_;
  }



  template <int dim>
  MaterialPoints<dim> &
  Model<dim>::points()
  {
    return points_;
  }



  template <int dim>
  double
  Model<dim>::time() const
  {
    return t_now;
  }



  template <int dim>
  std::vector<Tensor<2, dim>>
  Model<dim>::elastic_distortions(const TrilinosWrappers::MPI::Vector &u,
                                  const double                         t) const
  {
    // The growth of time t, not of the last set_time() (a failed step may
    // have moved the model on).
    GrowthLaw<dim> growth = growth_;
    growth.set_time(t, profile_);
    const unsigned int               nq = disc->quadrature.size();
    std::vector<Tensor<2, dim>>      A(points_.n_points(),
                                  Tensor<2, dim>(unit_symmetric_tensor<dim>()));
    FEValues<dim>                    fe_values(disc->mapping,
                            disc->fe,
                            disc->quadrature,
                            update_gradients);
    const FEValuesExtractors::Vector disp(0);
    std::vector<Tensor<2, dim>>      grads(nq);
    for (const auto &cell : disc->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        fe_values[disp].get_function_gradients(u, grads);
        for (unsigned int q = 0; q < nq; ++q)
        {
          const unsigned int   k = points_.index(cell->active_cell_index(), q);
          const Tensor<2, dim> G_inverse
            = growth.growth_tensor(points_.geometry(k)).inverse();
          A[k] = points_.has_prestrain()
                   ? deformation_gradient(grads[q]) * G_inverse
                       * points_.prestrain(k)
                   : deformation_gradient(grads[q]) * G_inverse;
        }
      }
    return A;
  }



  template class Model<2>;
  template class Model<3>;
} // namespace sulcus
