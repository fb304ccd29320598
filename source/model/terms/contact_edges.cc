#include <sulcus/physics/cortical_profile.h>
#include <sulcus/physics/growth_law.h>

#include <Sacado.hpp>

#include <algorithm>
#include <limits>
#include <set>

#include "contact_term.h"

/*
 * The edge guard of the contact term (3D). The vertex terms cannot see two
 * edges that pass through each other while every vertex stays outside the
 * other's skin; in a tight fold the elastic energy drives the surface into
 * just that, and the exact crossing test then stops Newton's descent. The
 * guard pushes such edges apart once they come closer than a fraction of
 * the skin, where a wall held by its vertex terms never brings them.
 */
namespace sulcus
{
  using namespace internal::contact;


  template <int dim>
  void
  ContactTerm<dim>::make_edge_lists(
    const std::vector<Point<dim>> &from,
    const std::vector<Point<dim>> &to,
    const std::function<std::vector<unsigned int>(const Point<dim> &,
                                                  const Point<dim> &)>
      &faces_in_box)
  {
    if constexpr (dim == 3)
    {
      const auto edge = [](unsigned int a, unsigned int b)
      {
        return a < b ? std::array<unsigned int, 2>{{a, b}}
                     : std::array<unsigned int, 2>{{b, a}};
      };
      if (edges.empty())
      {
        std::set<std::array<unsigned int, 2>> owned;
        for (unsigned int f = 0; f < surface.n_faces(); ++f)
          for (unsigned int k = 0; k < 3; ++k)
          {
            const auto e
              = edge(surface.face(f)[k], surface.face(f)[(k + 1) % 3]);
            if (surface.is_owned(e[0]))
              owned.insert(e);
          }
        edges.assign(owned.begin(), owned.end());
      }
      edge_candidates.assign(edges.size(), {});
      for (unsigned int i = 0; i < edges.size(); ++i)
      {
        const auto [a, b]    = edges[i];
        const double spacing = std::min(surface.spacing(a), surface.spacing(b));
        const double r       = proximity * spacing;
        Point<dim>   lo = from[a], hi = from[a];
        for (const Point<dim> *p : {&from[b], &to[a], &to[b]})
          for (unsigned int c = 0; c < dim; ++c)
          {
            lo[c] = std::min(lo[c], (*p)[c]);
            hi[c] = std::max(hi[c], (*p)[c]);
          }
        for (unsigned int c = 0; c < dim; ++c)
          lo[c] -= r, hi[c] += r;
        auto &list = edge_candidates[i];
        for (const unsigned int f : faces_in_box(lo, hi))
        {
          bool listed = false;
          for (unsigned int k = 0; k < 3; ++k)
          {
            const auto g
              = edge(surface.face(f)[k], surface.face(f)[(k + 1) % 3]);
            // Each pair once, at its first edge (in reach, each edge is in
            // the other's list). Edges that share a point in the reference
            // (a vertex, or a hanging vertex on a coarse edge) stay in
            // touch.
            if (g < edges[i])
              continue;
            if (closest_points(surface.reference(a),
                               surface.reference(b),
                               surface.reference(g[0]),
                               surface.reference(g[1]))
                  .distance
                <= 1e-9 * spacing)
              continue;
            list.push_back(g);
            listed = true;
          }
          if (listed)
            for (const unsigned int v : {a, b})
              if (pattern.emplace(v, f).second)
                changed = true;
        }
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
      }
    }
    else
    {
      (void)from;
      (void)to;
      (void)faces_in_box;
    }
  }



  template <int dim>
  unsigned int
  ContactTerm<dim>::add_edge_pairs(const bool      with_matrix,
                                   const AddLocal &add,
                                   double         &energy)
  {
    unsigned int acting = 0;
    edge_gaps.assign(edges.size(), std::numeric_limits<double>::infinity());
    if constexpr (dim == 3)
    {
      constexpr unsigned int N = 12;
      using AD1                = Sacado::Fad::SFad<double, N>;
      using AD2                = Sacado::Fad::SFad<AD1, N>;
      const double h           = access->growth.current_thickness();
      const double K           = access->profile.bulk_modulus(0., h);
      for (unsigned int i = 0; i < edges.size(); ++i)
      {
        const auto [a, b]    = edges[i];
        const double spacing = std::min(surface.spacing(a), surface.spacing(b));
        const double guard   = edge_guard * skin * spacing;
        // k A with k = κ K / a and the measure a² of an edge's share.
        const double kA = penalty * K * spacing;
        for (const auto &[c, d] : edge_candidates[i])
        {
          const SegmentPair pair = closest_points(surface.position(a),
                                                  surface.position(b),
                                                  surface.position(c),
                                                  surface.position(d));
          if (!(pair.distance < guard * (1. + 0.5 * onset)))
            continue;
          ++acting;
          edge_gaps[i] = std::min(edge_gaps[i], pair.distance);
          const std::array<unsigned int, 4>    v{{a, b, c, d}};
          std::vector<types::global_dof_index> dofs(N);
          AD2                                  x[N];
          for (unsigned int j = 0; j < 4; ++j)
            for (unsigned int k = 0; k < 3; ++k)
            {
              const unsigned int n = 3 * j + k;
              x[n]    = AD2(N, n, AD1(N, n, surface.position(v[j])[k]));
              dofs[n] = surface.dof(v[j], k);
            }
          const auto [distance, mollifier] = segment_distance<AD2>(x, pair);
          const AD2 e                      = mollifier * kA
                        * contact_potential<AD2>(distance,
                                                 guard,
                                                 onset * guard,
                                                 barrier * guard);
          add_differentiated(e, dofs, with_matrix, add, energy);
        }
      }
    }
    else
    {
      (void)with_matrix;
      (void)add;
      (void)energy;
    }
    return acting;
  }



  // The class is instantiated with contact_complex.cc; these members are
  // defined here.
  template void
  ContactTerm<2>::make_edge_lists(
    const std::vector<Point<2>> &,
    const std::vector<Point<2>> &,
    const std::function<std::vector<unsigned int>(const Point<2> &,
                                                  const Point<2> &)> &);
  template void
  ContactTerm<3>::make_edge_lists(
    const std::vector<Point<3>> &,
    const std::vector<Point<3>> &,
    const std::function<std::vector<unsigned int>(const Point<3> &,
                                                  const Point<3> &)> &);
  template unsigned int
  ContactTerm<2>::add_edge_pairs(bool, const AddLocal &, double &);
  template unsigned int
  ContactTerm<3>::add_edge_pairs(bool, const AddLocal &, double &);
} // namespace sulcus
