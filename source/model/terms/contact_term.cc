#include <deal.II/base/mpi.h>

#include <sulcus/base/input_error.h>
#include <sulcus/base/mpi_gather.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/growth_law.h>

#include <Sacado.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "contact_term.h"

namespace sulcus
{
  using namespace internal::contact;


  template <int dim>
  void
  ContactTerm<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Enable",
                      "auto",
                      Patterns::Selection("auto|true|false"),
                      "Self-contact of the outer surface (and contact with "
                      "the symmetry plane of a half brain). auto: on for "
                      "every scene whose surface can fold onto itself (all "
                      "but the box of the manufactured solutions) with Q1 "
                      "elements, off otherwise.");
    prm.declare_entry("Penalty factor",
                      "10",
                      Patterns::Double(),
                      "κ: the penalty stiffness is κ K / a for the bulk "
                      "modulus K of the cortex and the surface spacing a at "
                      "the vertex, so the penetration into the skin is "
                      "about the contact pressure / (2 κ K) times a.");
    prm.declare_entry("Skin",
                      "0.2",
                      Patterns::Double(),
                      "Thickness of the repulsive skin, a fraction of the "
                      "local surface spacing a: surfaces closer than this "
                      "push each other apart.");
    prm.declare_entry("Onset",
                      "0",
                      Patterns::Double(0.),
                      "Width, a fraction of the skin, over which the "
                      "penalty stiffness rises from zero to κ K / a, "
                      "centred on the skin distance (doc/theory.md, "
                      "\"Contact\"): the energy is then C² where a vertex "
                      "enters the skin. 0: the plain quadratic penalty (C¹).");
    prm.declare_entry("Edge guard",
                      "0.5",
                      Patterns::Double(0.),
                      "3D: two edges of the surface that share no point "
                      "push each other apart once they come closer than "
                      "this fraction of the skin (the vertex terms cannot "
                      "see edges passing through each other). 0: off.");
    prm.declare_entry("Barrier",
                      "0.5",
                      Patterns::Double(0.),
                      "Within this fraction of the skin (and of the edge "
                      "guard's distance) a barrier adds to the penalty a "
                      "force that grows without bound as the gap closes "
                      "(doc/theory.md, \"Contact\"), so walls pressed "
                      "harder than the penalty can hold still do not pass "
                      "through each other. 0: the penalty alone.");
    prm.declare_entry("Proximity",
                      "1",
                      Patterns::Double(),
                      "Faces within this fraction of a of a vertex are its "
                      "contact candidates; the lists are refreshed when a "
                      "vertex has moved half the margin (Proximity - "
                      "Skin (1 + Onset/2)) times the smallest a of the "
                      "surface.");
    prm.declare_entry("Symmetry plane",
                      "true",
                      Patterns::Bool(),
                      "For a half brain: the outer surface is also kept "
                      "off the symmetry plane by the same penalty.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  ContactTerm<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Contact");
    enable     = prm.get("Enable");
    penalty    = prm.get_double("Penalty factor");
    skin       = prm.get_double("Skin");
    onset      = prm.get_double("Onset");
    edge_guard = prm.get_double("Edge guard");
    barrier    = prm.get_double("Barrier");
    proximity  = prm.get_double("Proximity");
    use_plane  = prm.get_bool("Symmetry plane");
    prm.leave_subsection();
    if (!(penalty > 0.))
      throw InputError("Contact/Penalty factor",
                       "the penalty factor must be positive");
    if (!(skin > 0.))
      throw InputError("Contact/Skin", "the skin must be positive");
    if (!(onset < 2.))
      throw InputError("Contact/Onset",
                       "the onset width must be below 2 (twice the skin)");
    if (!(barrier <= 1.))
      throw InputError("Contact/Barrier",
                       "the barrier must lie within the skin (at most 1)");
    if (!(proximity > reach()))
      throw InputError("Contact/Proximity",
                       "the proximity distance must exceed the reach of the "
                       "skin, Skin · (1 + Onset / 2)");
  }



  template <int dim>
  void
  ContactTerm<dim>::initialize(const ModelAccess<dim> &a)
  {
    access = &a;
    on     = enable == "true"
         || (enable == "auto" && !a.scene.constrains_whole_boundary()
             && a.discretisation.degree == 1);
    if (on && a.discretisation.degree != 1)
      throw InputError("Contact/Enable",
                       "contact works on the mesh vertices of the surface: "
                       "it needs Discretization/Polynomial degree = 1");
  }



  namespace
  {
    template <int dim>
    std::array<double, dim>
    key_of(const Point<dim> &X)
    {
      std::array<double, dim> key;
      for (unsigned int d = 0; d < dim; ++d)
        key[d] = X[d];
      return key;
    }
  } // namespace



  template <int dim>
  void
  ContactTerm<dim>::keep_law_of(const Term<dim> &previous)
  {
    const auto *old = dynamic_cast<const ContactTerm<dim> *>(&previous);
    if (old == nullptr || !on)
      return;
    // The same mesh, moved: the same DoFs (the numbering does not depend
    // on the vertex positions), so a vertex is found by its first DoF.
    std::map<types::global_dof_index, unsigned int> old_vertex;
    for (unsigned int w = 0; w < old->surface.n_vertices(); ++w)
      old_vertex[old->surface.dof(w, 0)] = w;
    carried_law.clear();
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
    {
      const auto w = old_vertex.find(surface.dof(v, 0));
      if (w != old_vertex.end())
        carried_law[key_of(surface.reference(v))]
          = {old->surface.spacing(w->second),
             old->surface.tributary_measure(w->second)};
    }
    apply_carried_law();
  }



  template <int dim>
  void
  ContactTerm<dim>::apply_carried_law()
  {
    if (carried_law.empty())
      return;
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
    {
      const auto law = carried_law.find(key_of(surface.reference(v)));
      if (law != carried_law.end())
        surface.set_lengths(v, law->second.first, law->second.second);
    }
  }



  template <int dim>
  void
  ContactTerm<dim>::save_state(CheckpointRecord  &record,
                               const std::string &prefix) const
  {
    if (carried_law.empty())
      return;
    std::vector<double> numbers;
    for (const auto &[key, law] : carried_law)
    {
      numbers.insert(numbers.end(), key.begin(), key.end());
      numbers.push_back(law.first);
      numbers.push_back(law.second);
    }
    record.set(prefix + "carried_law", numbers);
  }



  template <int dim>
  void
  ContactTerm<dim>::load_state(const CheckpointRecord &record,
                               const std::string      &prefix)
  {
    if (!record.has(prefix + "carried_law"))
      return;
    const std::vector<double> numbers = record.numbers(prefix + "carried_law");
    carried_law.clear();
    for (std::size_t i = 0; i + dim + 2 <= numbers.size(); i += dim + 2)
    {
      VertexKey key;
      std::copy(numbers.begin() + i, numbers.begin() + i + dim, key.begin());
      carried_law[key] = {numbers[i + dim], numbers[i + dim + 1]};
    }
    apply_carried_law();
  }



  template <int dim>
  void
  ContactTerm<dim>::reinit()
  {
    surface.reinit(access->discretisation, access->scene.outer_surface_ids());
    slaves.clear();
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
      if (surface.is_owned(v))
        slaves.push_back(v);
    candidates.assign(slaves.size(), {});
    edges.clear();
    edge_candidates.clear();
    edge_pairs = 0;
    penetration.assign(slaves.size(), 0.);
    listed_at.clear();
    apply_carried_law();
    pattern.clear();
    changed = true;

    plane.reset();
    if (use_plane)
      plane = access->scene.symmetry_plane();
    if (plane)
    {
      // The body lies on the side of the mean of its surface.
      double mean = 0.;
      for (unsigned int v = 0; v < surface.n_vertices(); ++v)
        mean += surface.reference(v)[plane->axis] - plane->position;
      side = mean >= 0. ? 1. : -1.;
    }
  }



  template <int dim>
  std::vector<types::global_dof_index>
  ContactTerm<dim>::pair_dofs(const unsigned int s, const unsigned int f) const
  {
    std::vector<types::global_dof_index> dofs;
    for (unsigned int c = 0; c < dim; ++c)
      dofs.push_back(surface.dof(s, c));
    for (const unsigned int v : surface.face(f))
      for (unsigned int c = 0; c < dim; ++c)
        dofs.push_back(surface.dof(v, c));
    return dofs;
  }



  template <int dim>
  void
  ContactTerm<dim>::add_pair(const unsigned int s,
                             const unsigned int f,
                             const Feature     &feature,
                             const double       k,
                             const bool         with_matrix,
                             const AddLocal    &add,
                             double            &energy)
  {
    constexpr unsigned int N = n_pair_dofs<dim>;
    using AD1                = Sacado::Fad::SFad<double, N>;
    using AD2                = Sacado::Fad::SFad<AD1, N>;
    const double delta       = skin * surface.spacing(s);
    const double kA          = k * surface.tributary_measure(s);
    AD2          x[N];
    for (unsigned int c = 0; c < dim; ++c)
    {
      x[c] = AD2(N, c, AD1(N, c, surface.position(s)[c]));
      for (unsigned int j = 0; j < dim; ++j)
      {
        const unsigned int i = (j + 1) * dim + c;
        x[i] = AD2(N, i, AD1(N, i, surface.position(surface.face(f)[j])[c]));
      }
    }
    const AD2 e = kA
                  * internal::contact::contact_potential<AD2>(
                    feature_distance<dim>(x, feature),
                    delta,
                    onset * delta,
                    barrier * delta);
    add_differentiated(e, pair_dofs(s, f), with_matrix, add, energy);
  }



  template <int dim>
  void
  ContactTerm<dim>::add_condensed(std::vector<types::global_dof_index> dofs,
                                  FullMatrix<double>                   matrix,
                                  Vector<double>                       residual,
                                  const AddLocal &add) const
  {
    const bool with_matrix = matrix.m() > 0;
    surface.condense(dofs, matrix, residual);
    if (!with_matrix)
      matrix.reinit(dofs.size(), dofs.size());
    if (!dofs.empty())
      add(dofs, matrix, residual);
  }



  template <int dim>
  void
  ContactTerm<dim>::add_plane(const unsigned int s,
                              const double       k,
                              const bool         with_matrix,
                              const AddLocal    &add,
                              double            &energy)
  {
    using AD1          = Sacado::Fad::SFad<double, 1>;
    using AD2          = Sacado::Fad::SFad<AD1, 1>;
    const double delta = skin * surface.spacing(s);
    const double gap
      = side * (surface.position(s)[plane->axis] - plane->position);
    if (!(gap < reach() * surface.spacing(s)))
      return;
    const double kA = k * surface.tributary_measure(s);
    // The unknown is the slave's coordinate normal to the plane. The gap
    // is signed, so the penalty pushes back on either side and the plane
    // needs no barrier (a vertex of an imported mesh may start beyond it).
    const AD2 x(1, 0, AD1(1, 0, surface.position(s)[plane->axis]));
    const AD2 e = kA
                  * internal::contact::penalty_potential<AD2>(
                    delta - side * (x - plane->position), onset * delta);
    add_differentiated(
      e, {surface.dof(s, plane->axis)}, with_matrix, add, energy);
  }



  template <int dim>
  bool
  ContactTerm<dim>::assemble_global(const TrilinosWrappers::MPI::Vector &u,
                                    const bool      with_matrix,
                                    const AddLocal &add,
                                    double         &energy)
  {
    surface.update(u);
    const double h         = access->growth.current_thickness();
    const double K         = access->profile.bulk_modulus(0., h);
    const double tolerance = 1e-9;
    double       sum       = 0.;
    bool         crossed   = false;
    for (unsigned int i = 0; i < slaves.size(); ++i)
    {
      const unsigned int s     = slaves[i];
      const double       delta = skin * surface.spacing(s);
      const double       k     = penalty * K / surface.spacing(s);
      penetration[i]           = -std::numeric_limits<double>::infinity();
      for (const unsigned int f : candidates[i])
        if (!crossed && faces_meet(s, f))
        {
          crossed    = true;
          crossed_at = surface.position(s);
        }
      for (const Push &push : pushes(i))
      {
        add_pair(
          s, push.face, push.feature, push.weight * k, with_matrix, add, sum);
        if (push.weight > 0.)
          penetration[i] = std::max(penetration[i], delta - push.gap);
      }
      if (plane
          && std::abs(surface.reference(s)[plane->axis] - plane->position)
               > tolerance * surface.spacing(s))
      {
        add_plane(s, k, with_matrix, add, sum);
        const double gap
          = side * (surface.position(s)[plane->axis] - plane->position);
        if (gap < reach() * surface.spacing(s))
          penetration[i] = std::max(penetration[i], delta - gap);
      }
    }
    edge_gaps.clear();
    edge_pairs = edge_guard > 0. ? add_edge_pairs(with_matrix, add, sum) : 0;
    energy += sum;
    last_energy = sum;
    // A trial state in which a vertex went through a face is not
    // admissible (the Model reduces this over all ranks).
    return !crossed;
  }



  template <int dim>
  std::vector<std::vector<types::global_dof_index>>
  ContactTerm<dim>::coupled_dofs() const
  {
    std::vector<std::vector<types::global_dof_index>> sets;
    sets.reserve(pattern.size());
    for (const auto &[s, f] : pattern)
      sets.push_back(surface.condensed_dofs(pair_dofs(s, f)));
    changed = false;
    return sets;
  }



  template <int dim>
  bool
  ContactTerm<dim>::couplings_changed() const
  {
    return changed;
  }



  template <int dim>
  template <typename Demand>
  void
  ContactTerm<dim>::for_each_spring(const TrilinosWrappers::MPI::Vector &mass,
                                    const Demand &demand) const
  {
    const double h     = access->growth.current_thickness();
    const double K     = access->profile.bulk_modulus(0., h);
    const auto   owned = [&](const unsigned int v)
    {
      const auto dof = surface.dof(v, 0);
      return mass.in_local_range(dof) && mass(dof) > 0.;
    };
    // Per vertex the stiffest spring that presses it, as slave or wall.
    std::map<unsigned int, double> local;
    const auto spring = [&](const unsigned int v, const double stiffness)
    { local[v] = std::max(local[v], stiffness); };
    for (unsigned int i = 0; i < slaves.size(); ++i)
    {
      const unsigned int s = slaves[i];
      // Candidates listed at the proximity include faces near a graded or
      // curved surface's own second ring, which never push: only a slave
      // with a candidate within reach counts (the explicit integrator asks
      // at every step, so the step shortens as soon as a pair engages).
      const Point<dim> &x_s     = surface.position(s);
      const double      range   = reach() * surface.spacing(s);
      double            nearest = range;
      unsigned int      wall    = numbers::invalid_unsigned_int;
      for (const unsigned int f : candidates[i])
      {
        const auto points = face_points(f);
        if (!(box_distance_square<dim>(x_s, points) < nearest * nearest))
          continue;
        const auto   x = pair_coordinates<dim>(x_s, points);
        const double d
          = feature_distance<dim>(x.data(), nearest_feature<dim>(x_s, points));
        if (d < nearest)
        {
          nearest = d;
          wall    = f;
        }
      }
      const bool near = wall != numbers::invalid_unsigned_int;
      const bool on_plane
        = plane
          && std::abs(surface.position(s)[plane->axis] - plane->position)
               < proximity * surface.spacing(s);
      if ((!near && !on_plane) || !owned(s))
        continue;
      // The barrier stiffens a pair as its gap closes: the gap of the last
      // assembly (the integrator assembles before it asks).
      const double delta = skin * surface.spacing(s);
      const double kA
        = penalty * K / surface.spacing(s) * surface.tributary_measure(s)
          * (1.
             + internal::contact::barrier_stiffness(delta - penetration[i],
                                                    barrier * delta));
      spring(s, (near ? 2. : 1.) * kA);
      // The pair k A g gᵀ (g the slave's 1 and the wall's weights, which
      // sum to one) has the frequency k A (1/m_s + Σ w_j²/m_j), at most
      // k A (1/m_s + 1/min m_j): a spring of 2 k A at the slave and at each
      // vertex of its wall bounds it, whatever the masses, and raising
      // both to 2 k A / ω² brings it to ω².
      if (near)
        for (const unsigned int v : surface.face(wall))
          spring(v, 2. * kA);
    }
    // Two edges pressed by the guard, with the mass of the owned end.
    for (unsigned int i = 0; i < std::min(edge_gaps.size(), edges.size()); ++i)
    {
      const auto [a, b] = edges[i];
      if (!std::isfinite(edge_gaps[i]) || !owned(a))
        continue;
      const double spacing = std::min(surface.spacing(a), surface.spacing(b));
      const double guard   = edge_guard * skin * spacing;
      const double kA
        = penalty * K * spacing
          * (1.
             + internal::contact::barrier_stiffness(edge_gaps[i],
                                                    barrier * guard));
      spring(a, 2. * kA);
    }
    // Walls at a rank's border have vertices that another rank owns: each
    // vertex's springs meet where its mass is.
    std::vector<double> foreign;
    for (const auto &[v, stiffness] : local)
      if (!owned(v))
        foreign.insert(foreign.end(), {double(v), stiffness});
    const std::vector<double> all_foreign
      = all_gather_doubles(access->discretisation.comm, foreign);
    for (std::size_t i = 0; i < all_foreign.size(); i += 2)
    {
      const auto v = static_cast<unsigned int>(all_foreign[i]);
      if (owned(v))
        local[v] = std::max(local[v], all_foreign[i + 1]);
    }
    for (const auto &[v, stiffness] : local)
      if (owned(v))
        demand(v, stiffness);
  }



  template <int dim>
  double
  ContactTerm<dim>::frequency_bound(
    const TrilinosWrappers::MPI::Vector &mass) const
  {
    double bound = 0.;
    for_each_spring(mass,
                    [&](const unsigned int v, const double stiffness) {
                      bound
                        = std::max(bound, stiffness / mass(surface.dof(v, 0)));
                    });
    return bound;
  }



  template <int dim>
  bool
  ContactTerm<dim>::bounds_its_frequency() const
  {
    return true;
  }



  template <int dim>
  double
  ContactTerm<dim>::raise_mass(TrilinosWrappers::MPI::Vector &mass,
                               const double omega_square) const
  {
    // Written through the local range (the vertices are owned): no
    // compress.
    const auto first = mass.local_range().first;
    std::vector<std::pair<unsigned int, double>> springs;
    for_each_spring(mass,
                    [&](const unsigned int v, const double stiffness)
                    {
                      springs.emplace_back(v, stiffness);
                      const double needed = stiffness / omega_square;
                      for (unsigned int c = 0; c < dim; ++c)
                      {
                        double &m = mass.begin()[surface.dof(v, c) - first];
                        m         = std::max(m, needed);
                      }
                    });
    // The bound of the raised mass, as frequency_bound() would find it.
    double bound = 0.;
    for (const auto &[v, stiffness] : springs)
      bound = std::max(bound, stiffness / mass(surface.dof(v, 0)));
    return bound;
  }



  template <int dim>
  std::vector<std::pair<std::string, double>>
  ContactTerm<dim>::statistics() const
  {
    const MPI_Comm comm    = access->discretisation.comm;
    const double   none    = -std::numeric_limits<double>::infinity();
    double         largest = none, relative = none, pairs = 0.;
    for (unsigned int i = 0; i < slaves.size(); ++i)
      if (penetration[i] > none)
      {
        pairs += 1.;
        largest = std::max(largest, penetration[i]);
        relative
          = std::max(relative, penetration[i] / surface.spacing(slaves[i]));
      }
    // Slaves held in the onset band have δ − φ < 0; with none in contact
    // the columns read 0.
    const double n       = Utilities::MPI::sum(pairs, comm);
    const auto   reduced = [&](const double v)
    { return n > 0. ? Utilities::MPI::max(v, comm) : 0.; };
    return {{"contact_pairs", n},
            {"contact_edge_pairs",
             Utilities::MPI::sum(double(edge_pairs), comm)},
            {"contact_energy", Utilities::MPI::sum(last_energy, comm)},
            {"max_penetration", reduced(largest)},
            {"max_relative_penetration", reduced(relative)}};
  }



  template <int dim>
  std::map<types::global_dof_index, double>
  ContactTerm<dim>::surface_field(const std::string &field) const
  {
    std::map<types::global_dof_index, double> values;
    if (field != "penetration")
      return values;
    std::vector<double> local;
    for (unsigned int i = 0; i < slaves.size(); ++i)
      local.insert(local.end(),
                   {double(surface.dof(slaves[i], 0)),
                    std::max(penetration[i], 0.)});
    const std::vector<double> all
      = all_gather_doubles(access->discretisation.comm, local);
    for (std::size_t i = 0; i < all.size(); i += 2)
      values[static_cast<types::global_dof_index>(all[i])] = all[i + 1];
    return values;
  }
} // namespace sulcus

SULCUS_REGISTER_TERM(sulcus::ContactTerm,
                     "self-contact",
                     "penalty contact of the outer surface with itself and "
                     "with the symmetry plane of a half brain.",
                     3)
