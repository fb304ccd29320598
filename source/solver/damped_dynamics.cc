#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/solver/damped_dynamics.h>
#include <sulcus/solver/element_frequency.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace sulcus
{
  namespace
  {
    /** A number in [-1, 1] from a key (splitmix64). */
    double
    pseudo_random(const std::uint64_t key)
    {
      std::uint64_t z = key + 0x9e3779b97f4a7c15ULL;
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      z               = z ^ (z >> 31);
      return 2. * static_cast<double>(z >> 11) / 9007199254740992. - 1.;
    }

    /** The largest eigenpair of the Lanczos tridiagonal (α, β). */
    FrequencyEstimate
    top_of_tridiagonal(const std::vector<double> &alpha,
                       const std::vector<double> &beta,
                       const double               last_beta)
    {
      const unsigned int       m = alpha.size();
      LAPACKFullMatrix<double> T(m, m);
      for (unsigned int i = 0; i < m; ++i)
      {
        T(i, i) = alpha[i];
        if (i + 1 < m)
          T(i, i + 1) = T(i + 1, i) = beta[i];
      }
      double span = 0.;
      for (unsigned int i = 0; i < m; ++i)
        span = std::max(span,
                        std::abs(alpha[i]) + (i < beta.size() ? beta[i] : 0.)
                          + (i > 0 ? beta[i - 1] : 0.));
      Vector<double>     values;
      FullMatrix<double> vectors;
      T.compute_eigenvalues_symmetric(
        -2. * span - 1., 2. * span + 1., 0., values, vectors);
      unsigned int top = 0;
      for (unsigned int i = 1; i < values.size(); ++i)
        if (values(i) > values(top))
          top = i;
      FrequencyEstimate e;
      e.ritz       = values(top);
      e.upper      = e.ritz + std::abs(last_beta * vectors(m - 1, top));
      e.iterations = m;
      return e;
    }
  } // namespace



  template <int dim>
  DampedDynamics<dim>::DampedDynamics(const Discretisation<dim> &discretisation,
                                      Model<dim>                &model,
                                      TimerOutput               &timer)
      : disc(discretisation)
      , model(model)
      , timer(timer)
      , has_contact(model.has_term("self-contact"))
      , spectral_terms(TermSet::all)
  {
  }



  template <int dim>
  void
  DampedDynamics<dim>::estimate_without_contact(const bool without)
  {
    spectral_terms
      = without && has_contact ? TermSet::without_bounded : TermSet::all;
  }



  template <int dim>
  typename DampedDynamics<dim>::MassScaling
  DampedDynamics<dim>::reinit(const double density, const double scaling_size)
  {
    for (auto *v : owned_vectors(*this))
      disc.reinit_owned(*v);
    mass_density             = density;
    mass_scaling_size        = scaling_size;
    const MassScaling result = assemble_mass(nullptr);
    keep_as_base_mass();
    return result;
  }



  template <int dim>
  typename DampedDynamics<dim>::MassScaling
  DampedDynamics<dim>::assemble_mass(
    const TrilinosWrappers::MPI::Vector *displacement)
  {
    // Per cell: the density and, for the report, the volumes with and
    // without scaling.
    double                scaled = 0., volume = 0., scaled_volume = 0.;
    double                stiffest = 0.;
    ElementFrequency<dim> frequency(disc.mapping,
                                    disc.fe,
                                    disc.quadrature,
                                    model.profile().bulk_ratio);
    // A cube of edge a has ω² = ω²_unit / a²: a cell above that is made
    // heavier by the ratio, so that its own limit is the cube's.
    const double   limit = mass_scaling_size > 0.
                             ? frequency.unit_cube_omega_square()
                               / (mass_scaling_size * mass_scaling_size)
                             : 0.;
    Vector<double> local;
    model.assemble_lumped_mass(
      mass,
      [&](const typename DoFHandler<dim>::active_cell_iterator &cell)
      {
        double omega_square = 0.;
        if (limit > 0. && displacement != nullptr)
        {
          local.reinit(cell->get_fe().n_dofs_per_cell());
          cell->get_dof_values(*displacement, local);
          omega_square = frequency.omega_square(cell, local);
        }
        else if (limit > 0.)
          omega_square = frequency.omega_square(cell);
        const double factor  = omega_square > limit ? omega_square / limit : 1.;
        stiffest             = std::max(stiffest, omega_square);
        const double measure = cell->measure();
        scaled += factor > 1. ? 1. : 0.;
        volume += measure;
        scaled_volume += factor * measure;
        return mass_density * factor;
      });
    MassScaling  result;
    const double cells = Utilities::MPI::sum(
      1. * disc.triangulation.n_locally_owned_active_cells(), disc.comm);
    result.scaled_cells = Utilities::MPI::sum(scaled, disc.comm) / cells;
    result.added_mass   = Utilities::MPI::sum(scaled_volume, disc.comm)
                          / Utilities::MPI::sum(volume, disc.comm)
                        - 1.;
    stiffest = Utilities::MPI::max(stiffest, disc.comm);
    if (stiffest > 0.)
      result.stiffest_size = mass_scaling_size * std::sqrt(limit / stiffest);
    return result;
  }



  template <int dim>
  typename DampedDynamics<dim>::MassScaling
  DampedDynamics<dim>::follow_deformation(
    const TrilinosWrappers::MPI::Vector &u,
    TrilinosWrappers::MPI::Vector       *v)
  {
    TimerOutput::Scope            scope(timer, "mass scaling");
    TrilinosWrappers::MPI::Vector ghosted;
    disc.reinit_ghosted(ghosted);
    ghosted            = u;
    scratch            = mass;
    MassScaling result = assemble_mass(&ghosted);
    // A node made heavier keeps its momentum, a lighter one its velocity:
    // either way the kinetic energy does not grow. Whether the spectrum
    // may have risen is a matter of the masses without the contact mass
    // scaling, which each reported step applies afresh.
    double lightest = 1.;
    for (unsigned int k = 0; k < disc.owned_dofs.n_elements(); ++k)
    {
      const double before = scratch.begin()[k], after = mass.begin()[k];
      if (v != nullptr && after > before)
        v->begin()[k] *= before / after;
      if (base_mass.begin()[k] > 0.)
        lightest = std::min(lightest, after / base_mass.begin()[k]);
    }
    result.lightest = Utilities::MPI::min(lightest, disc.comm);
    keep_as_base_mass();
    return result;
  }



  template <int dim>
  void
  DampedDynamics<dim>::lanczos_start(TrilinosWrappers::MPI::Vector &q) const
  {
    // The key of a DoF is its support point on the reference mesh and its
    // component, which do not depend on the partition (the global DoF
    // numbers do): the same start vector, so the same estimate to
    // round-off on any number of ranks.
    const FiniteElement<dim>            &fe = disc.dof_handler.get_fe();
    FEValues<dim>                        fe_values(disc.mapping,
                            fe,
                            Quadrature<dim>(fe.get_unit_support_points()),
                            update_quadrature_points);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    q = 0.;
    for (const auto &cell : disc.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
        {
          if (!disc.owned_dofs.is_element(dofs[i]))
            continue;
          const unsigned int k = disc.owned_dofs.index_within_set(dofs[i]);
          if (!(inverse_mass.begin()[k] > 0.))
            continue;
          const Point<dim> &point = fe_values.quadrature_point(i);
          std::uint64_t     key   = fe.system_to_component_index(i).first;
          for (unsigned int d = 0; d < dim; ++d)
            key = key * 0x100000001b3ULL
                  ^ static_cast<std::uint64_t>(
                    std::llround(point[d] * 1073741824.));
          q.begin()[k] = pseudo_random(key);
        }
      }
  }



  template <int dim>
  void
  DampedDynamics<dim>::keep_as_base_mass()
  {
    base_mass  = mass;
    total_mass = base_mass.l1_norm();
    update_inverse_mass();
  }



  template <int dim>
  void
  DampedDynamics<dim>::update_inverse_mass()
  {
    // The owned DoFs of a p4est mesh are one contiguous range, in the
    // order of the local elements.
    for (unsigned int k = 0; k < disc.owned_dofs.n_elements(); ++k)
    {
      const auto   i          = disc.owned_dofs.nth_index_in_set(k);
      const double m          = mass.begin()[k];
      const bool   free       = !disc.constraints.is_constrained(i) && m > 0.;
      inverse_mass.begin()[k] = free ? 1. / m : 0.;
    }
  }



  template <int dim>
  typename DampedDynamics<dim>::CouplingLimit
  DampedDynamics<dim>::limit_coupling(const double omega_square,
                                      TrilinosWrappers::MPI::Vector &v)
  {
    scratch = mass;
    CouplingLimit result;
    result.bound   = model.raise_mass(mass, omega_square);
    bool   changed = false;
    double added   = 0.;
    for (unsigned int k = 0; k < disc.owned_dofs.n_elements(); ++k)
    {
      if (mass.begin()[k] > scratch.begin()[k])
      {
        v.begin()[k] *= scratch.begin()[k] / mass.begin()[k];
        changed = true;
      }
      added += mass.begin()[k] - base_mass.begin()[k];
    }
    if (changed)
      update_inverse_mass();
    result.added_mass = Utilities::MPI::sum(added, disc.comm) / total_mass;
    return result;
  }



  template <int dim>
  void
  DampedDynamics<dim>::restore_mass()
  {
    mass = base_mass;
    update_inverse_mass();
  }



  template <int dim>
  std::size_t
  DampedDynamics<dim>::memory_consumption() const
  {
    std::size_t bytes = 0;
    for (const auto *v : owned_vectors(*this))
      bytes += v->memory_consumption();
    return bytes;
  }



  template <int dim>
  Assembly
  DampedDynamics<dim>::evaluate(const TrilinosWrappers::MPI::Vector &u,
                                const double                         t)
  {
    // No step length: the pseudo-viscosity of the quasi-static steps is
    // off, the damping of the dynamics takes its place.
    model.set_time(t, 0.);
    if (has_contact)
      model.prepare_step(u);
    return model.assemble(u, base_force, nullptr);
  }



  template <int dim>
  const TrilinosWrappers::MPI::Vector &
  DampedDynamics<dim>::residual() const
  {
    return base_force;
  }



  template <int dim>
  void
  DampedDynamics<dim>::step(TrilinosWrappers::MPI::Vector &u,
                            TrilinosWrappers::MPI::Vector &v,
                            const double                   dt,
                            const double                   gamma) const
  {
    const double c = 0.5 * gamma * dt;
    // v⁺ = ((1 - c) v - Δt M⁻¹ R) / (1 + c); constrained DoFs have no mass
    // entry and stay at rest, the constraints then give them their values.
    scratch = base_force;
    scratch.scale(inverse_mass);
    v.sadd((1. - c) / (1. + c), -dt / (1. + c), scratch);
    u.add(dt, v);
    disc.constraints.distribute(u);
  }



  template <int dim>
  double
  DampedDynamics<dim>::kinetic_energy(
    const TrilinosWrappers::MPI::Vector &v) const
  {
    double sum = 0.;
    for (unsigned int k = 0; k < disc.owned_dofs.n_elements(); ++k)
      if (inverse_mass.begin()[k] > 0.)
        sum += mass.begin()[k] * v.begin()[k] * v.begin()[k];
    return 0.5 * Utilities::MPI::sum(sum, disc.comm);
  }



  template <int dim>
  double
  DampedDynamics<dim>::coupling_bound() const
  {
    return model.frequency_bound(mass);
  }



  template <int dim>
  void
  DampedDynamics<dim>::apply_scaled_tangent(
    const TrilinosWrappers::MPI::Vector &state,
    const TrilinosWrappers::MPI::Vector &state_force,
    const TrilinosWrappers::MPI::Vector &w,
    TrilinosWrappers::MPI::Vector       &result)
  {
    // M^-1/2 (0 at constrained DoFs) from the stored mass: one vector
    // fewer to keep than a stored copy, and the estimate is rare.
    const auto scale_by_inverse_sqrt_mass
      = [&](TrilinosWrappers::MPI::Vector &x)
    {
      for (unsigned int k = 0; k < disc.owned_dofs.n_elements(); ++k)
        x.begin()[k] *= inverse_mass.begin()[k] > 0.
                          ? 1. / std::sqrt(mass.begin()[k])
                          : 0.;
    };
    // K y by a directional difference of R at the state, with a
    // perturbation 1e-7 of the displacement's size.
    TrilinosWrappers::MPI::Vector y = w;
    scale_by_inverse_sqrt_mass(y);
    const double y_max = y.linfty_norm();
    result             = 0.;
    if (!(y_max > 0.))
      return;
    double epsilon = 1e-7 * (1. + state.linfty_norm()) / y_max;
    for (unsigned int attempt = 0;; ++attempt)
    {
      TrilinosWrappers::MPI::Vector perturbed = state;
      perturbed.add(epsilon, y);
      disc.constraints.distribute(perturbed);
      if (model.assemble(perturbed, force, nullptr, nullptr, spectral_terms)
            .valid
          || attempt == 8)
        break;
      epsilon /= 16.;
    }
    result = force;
    result.add(-1., state_force);
    result /= epsilon;
    scale_by_inverse_sqrt_mass(result);
  }



  template <int dim>
  FrequencyEstimate
  DampedDynamics<dim>::estimate_frequency(
    const TrilinosWrappers::MPI::Vector &u,
    const double                         t,
    const unsigned int                   iterations)
  {
    TimerOutput::Scope scope(timer, "stable step estimate");
    evaluate(u, t);
    // The residual of the terms the estimate takes, at u (which stays as
    // it is while the estimate differentiates there).
    TrilinosWrappers::MPI::Vector spectral_force;
    if (spectral_terms != TermSet::all)
    {
      disc.reinit_owned(spectral_force);
      model.assemble(u, spectral_force, nullptr, nullptr, spectral_terms);
    }
    const TrilinosWrappers::MPI::Vector &state_force
      = spectral_terms == TermSet::all ? base_force : spectral_force;
    TrilinosWrappers::MPI::Vector q, q_old, z;
    for (auto *v : {&q, &q_old, &z})
      disc.reinit_owned(*v);
    lanczos_start(q);
    q /= q.l2_norm();

    std::vector<double> alpha, beta;
    double              last_beta = 0., beta_old = 0.;
    for (unsigned int j = 0; j < iterations; ++j)
    {
      apply_scaled_tangent(u, state_force, q, z);
      z.add(-beta_old, q_old);
      const double a = z * q;
      z.add(-a, q);
      alpha.push_back(a);
      last_beta = z.l2_norm();
      // An invariant subspace: the Ritz values are eigenvalues.
      if (!(last_beta > 1e-12 * std::abs(a)) || j + 1 == iterations)
        break;
      beta.push_back(last_beta);
      q_old = q;
      q     = z;
      q /= last_beta;
      beta_old = last_beta;
    }
    FrequencyEstimate e = top_of_tridiagonal(
      alpha, beta, last_beta > 1e-12 * std::abs(alpha.back()) ? last_beta : 0.);
    e.couplings = coupling_bound();
    return e;
  }



  template class DampedDynamics<2>;
  template class DampedDynamics<3>;
} // namespace sulcus
