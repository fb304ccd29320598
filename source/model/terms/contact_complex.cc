#include <deal.II/base/mpi.h>

#include <sulcus/surface/triangle_intersections.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <limits>
#include <set>

#include "contact_term.h"

/*
 * The part of the contact term that finds what a slave touches: the
 * candidate lists (R-tree), the terms of its complex of nearby faces and
 * the exact crossing test.
 */
namespace sulcus
{
  using namespace internal::contact;
  namespace bg  = boost::geometry;
  namespace bgi = boost::geometry::index;


  template <int dim>
  double
  ContactTerm<dim>::largest_move() const
  {
    if (listed_at.size() != surface.n_vertices())
      return std::numeric_limits<double>::max();
    // Measured against the smallest spacing, not each vertex's own: a
    // pair is listed within Proximity · a_s of its slave s, and a face of
    // larger cells that moved half the margin of its own spacing could
    // otherwise come within the reach of s unlisted, and enter the lists
    // at the next refresh already deep in the skin: a jump of the energy.
    double largest = 0., smallest = std::numeric_limits<double>::max();
    for (unsigned int v = 0; v < surface.n_vertices(); ++v)
    {
      largest  = std::max(largest, surface.position(v).distance(listed_at[v]));
      smallest = std::min(smallest, surface.spacing(v));
    }
    return largest / smallest;
  }



  template <int dim>
  std::vector<Point<dim>>
  ContactTerm<dim>::positions() const
  {
    std::vector<Point<dim>> x(surface.n_vertices());
    for (unsigned int v = 0; v < x.size(); ++v)
      x[v] = surface.position(v);
    return x;
  }



  template <int dim>
  void
  ContactTerm<dim>::make_lists(const std::vector<Point<dim>> &from,
                               const std::vector<Point<dim>> &to)
  {
    using BoostPoint    = bg::model::point<double, dim, bg::cs::cartesian>;
    using Box           = bg::model::box<BoostPoint>;
    const auto to_boost = [](const Point<dim> &p)
    {
      BoostPoint q;
      bg::set<0>(q, p[0]);
      bg::set<1>(q, p[1]);
      if constexpr (dim == 3)
        bg::set<2>(q, p[2]);
      return q;
    };
    // The box of vertex v's two positions, widened by r.
    const auto box_of = [&](const unsigned int v, const double r)
    {
      Point<dim> lo, hi;
      for (unsigned int c = 0; c < dim; ++c)
      {
        lo[c] = std::min(from[v][c], to[v][c]) - r;
        hi[c] = std::max(from[v][c], to[v][c]) + r;
      }
      return std::make_pair(lo, hi);
    };
    std::vector<std::pair<Box, unsigned int>> boxes;
    for (unsigned int f = 0; f < surface.n_faces(); ++f)
    {
      auto [lo, hi] = box_of(surface.face(f)[0], 0.);
      for (const unsigned int v : surface.face(f))
      {
        const auto [l, h] = box_of(v, 0.);
        for (unsigned int c = 0; c < dim; ++c)
        {
          lo[c] = std::min(lo[c], l[c]);
          hi[c] = std::max(hi[c], h[c]);
        }
      }
      boxes.emplace_back(Box(to_boost(lo), to_boost(hi)), f);
    }
    const bgi::rtree<std::pair<Box, unsigned int>, bgi::rstar<16>> tree(
      boxes.begin(), boxes.end());

    for (unsigned int i = 0; i < slaves.size(); ++i)
    {
      const unsigned int s = slaves[i];
      const auto [lo, hi]  = box_of(s, proximity * surface.spacing(s));
      candidates[i].clear();
      const auto &own = surface.faces_touching(s);
      for (auto it
           = tree.qbegin(bgi::intersects(Box(to_boost(lo), to_boost(hi))));
           it != tree.qend();
           ++it)
        if (std::find(own.begin(), own.end(), it->second) == own.end())
          candidates[i].push_back(it->second);
      std::sort(candidates[i].begin(), candidates[i].end());
      for (const unsigned int f : candidates[i])
        if (pattern.emplace(s, f).second)
          changed = true;
    }
    if constexpr (dim == 3)
      if (edge_guard > 0.)
        make_edge_lists(from,
                        to,
                        [&](const Point<dim> &lo, const Point<dim> &hi)
                        {
                          std::vector<unsigned int> faces;
                          for (auto it = tree.qbegin(bgi::intersects(
                                 Box(to_boost(lo), to_boost(hi))));
                               it != tree.qend();
                               ++it)
                            faces.push_back(it->second);
                          return faces;
                        });
    listed_at = to;
    // Every rank must know whether any rank's pattern grew.
    changed
      = Utilities::MPI::max(changed ? 1 : 0, access->discretisation.comm) == 1;
  }



  template <int dim>
  void
  ContactTerm<dim>::prepare_step(const TrilinosWrappers::MPI::Vector &u,
                                 const TrilinosWrappers::MPI::Vector *end)
  {
    surface.update(u);
    const std::vector<Point<dim>> start = positions();
    if (end != nullptr)
    {
      surface.update(*end);
      make_lists(start, positions());
      surface.update(u);
      return;
    }
    // The positions are replicated: every rank sees the same largest move.
    if (largest_move() > 0.5 * (proximity - reach()))
      make_lists(start, start);
  }



  template <int dim>
  std::vector<typename ContactTerm<dim>::Push>
  ContactTerm<dim>::pushes(const unsigned int i) const
  {
    const unsigned int s         = slaves[i];
    const Point<dim>  &x_s       = surface.position(s);
    const double       delta     = skin * surface.spacing(s);
    const double       tolerance = 1e-9 * delta;
    const auto        &own       = surface.faces_touching(s);
    // Every term of the complex is a feature of a candidate face, no
    // nearer than the face itself: with no face within reach, nothing
    // pushes (most slaves at most times). The box screens the distance,
    // and the nearest features found here are the candidates' own terms.
    const double      R = reach() * surface.spacing(s);
    std::vector<Push> result;
    bool              any_near = false;
    for (const unsigned int f : candidates[i])
    {
      const auto points = face_points(f);
      if (!(box_distance_square<dim>(x_s, points) < R * R))
        continue;
      const Feature feature = nearest_feature<dim>(x_s, points);
      const auto    x       = pair_coordinates<dim>(x_s, points);
      const double  phi     = feature_distance<dim>(x.data(), feature);
      if (!(phi < R))
        continue;
      any_near = true;
      // An edge or a vertex met exactly has no direction to push along.
      if (feature.kind == Feature::interior || phi > tolerance)
        result.push_back({f, feature, phi, 1.});
    }
    if (!any_near)
      return {};
    const auto is_candidate = [&](const unsigned int f) {
      return std::binary_search(candidates[i].begin(), candidates[i].end(), f);
    };
    // The faces of the complex: the candidates and the faces at s.
    const auto present = [&](const unsigned int f) {
      return is_candidate(f) || std::binary_search(own.begin(), own.end(), f);
    };
    // The terms of shared cells, by the same rule as the candidates'.
    const auto add
      = [&](const unsigned int f, const Feature &feature, const double weight)
    {
      const auto   x   = pair_coordinates<dim>(x_s, face_points(f));
      const double phi = feature_distance<dim>(x.data(), feature);
      if (phi < R && (feature.kind == Feature::interior || phi > tolerance))
        result.push_back({f, feature, phi, weight});
    };
    const auto index_in = [this](const unsigned int f, const unsigned int v)
    {
      const auto &face = surface.face(f);
      return static_cast<unsigned int>(std::find(face.begin(), face.end(), v)
                                       - face.begin());
    };

    // The faces of the complex through the segment a–b (both ends on it;
    // a face touching a hanging vertex counts).
    const auto faces_at_edge = [&](const unsigned int a, const unsigned int b)
    {
      const auto               &at_b = surface.faces_touching(b);
      std::vector<unsigned int> at;
      for (const unsigned int f : surface.faces_touching(a))
        if (present(f) && std::binary_search(at_b.begin(), at_b.end(), f))
          at.push_back(f);
      return at;
    };
    // A candidate among @p faces that has @p a and @p b as vertices (one
    // exists: the cell is a candidate's), so its term is that face's
    // feature.
    const auto face_with = [&](const std::vector<unsigned int> &faces,
                               const unsigned int               a,
                               const unsigned int               b)
    {
      for (const unsigned int g : faces)
        if (is_candidate(g) && index_in(g, a) < dim && index_in(g, b) < dim)
          return g;
      Assert(false, ExcInternalError());
      return faces[0];
    };

    std::set<unsigned int>                          vertices;
    std::set<std::pair<unsigned int, unsigned int>> edges;
    for (const unsigned int f : candidates[i])
    {
      const auto &face = surface.face(f);
      for (unsigned int k = 0; k < dim; ++k)
      {
        vertices.insert(face[k]);
        if constexpr (dim == 3)
          edges.emplace(std::min(face[k], face[(k + 1) % 3]),
                        std::max(face[k], face[(k + 1) % 3]));
      }
    }
    // Cells shared by two faces of the complex, with their weights in the
    // nerve; a cell containing s is at distance zero, its term a constant.
    for (const auto &[a, b] : edges)
      if (a != s && b != s)
      {
        const auto at = faces_at_edge(a, b);
        if (at.size() == 2)
        {
          // The nearest part of the segment: its inside or an end.
          const unsigned int f = face_with(at, a, b);
          const double       l
            = projection(x_s, surface.position(a), surface.position(b));
          const unsigned int nearest = l <= 0. ? a : b;
          add(f,
              l > 0. && l < 1.
                ? Feature{Feature::edge, index_in(f, a), index_in(f, b)}
                : Feature{Feature::vertex, index_in(f, nearest), 0},
              -1.);
        }
      }
    for (const unsigned int v : vertices)
      if (v != s)
      {
        std::vector<unsigned int> at;
        for (const unsigned int g : surface.faces_touching(v))
          if (present(g))
            at.push_back(g);
        // 1 − (faces at v) + (edges at v shared by two of them).
        double weight = 1. - at.size();
        if constexpr (dim == 3)
        {
          std::set<unsigned int> ends;
          for (const unsigned int g : at)
            for (const unsigned int w : surface.face(g))
              if (w != v && faces_at_edge(v, w).size() == 2)
                ends.insert(w);
          weight += ends.size();
        }
        if (weight != 0.)
        {
          const unsigned int f = face_with(at, v, v);
          add(f, {Feature::vertex, index_in(f, v), 0}, weight);
        }
      }
    return result;
  }



  template <int dim>
  std::array<const Point<dim> *, dim>
  ContactTerm<dim>::face_points(const unsigned int f) const
  {
    std::array<const Point<dim> *, dim> points;
    for (unsigned int j = 0; j < dim; ++j)
      points[j] = &surface.position(surface.face(f)[j]);
    return points;
  }



  template <int dim>
  bool
  ContactTerm<dim>::faces_meet(const unsigned int s, const unsigned int f) const
  {
    const auto &other = surface.face(f);
    for (const unsigned int g : surface.faces_at(s))
    {
      if (boxes_apart<dim>(face_points(g), face_points(f)))
        continue;
      // Faces that touch in the reference (a vertex, an edge or a hanging
      // vertex in common) stay in touch; they cross only by inverting a
      // cell, which det F > 0 refuses.
      if (surface.touch(g, f))
        continue;
      const auto &own = surface.face(g);
      if constexpr (dim == 2)
      {
        if (segments_meet(surface.position(own[0]),
                          surface.position(own[1]),
                          surface.position(other[0]),
                          surface.position(other[1])))
          return true;
      }
      else
      {
        std::array<Point<3>, 3> t, u;
        for (unsigned int k = 0; k < 3; ++k)
        {
          t[k] = surface.position(own[k]);
          u[k] = surface.position(other[k]);
        }
        if (triangles_meet(t, u))
          return true;
      }
    }
    return false;
  }



  template <int dim>
  bool
  ContactTerm<dim>::state_covered(const TrilinosWrappers::MPI::Vector &u)
  {
    surface.update(u);
    if (largest_move() <= 0.5 * (proximity - reach()))
      return true;
    if (listed_at.size() != surface.n_vertices())
      return false;
    // Found again, swept from where the lists were made: the state stands
    // if the new candidates add no term and meet no face, on every rank.
    std::vector<std::vector<Push>> before(slaves.size());
    for (unsigned int i = 0; i < slaves.size(); ++i)
      before[i] = pushes(i);
    const std::vector<std::vector<unsigned int>> old = candidates;
    make_lists(listed_at, positions());
    bool same = true;
    for (unsigned int i = 0; i < slaves.size() && same; ++i)
    {
      const std::vector<Push> after = pushes(i);
      same                          = after.size() == before[i].size();
      for (unsigned int k = 0; k < after.size() && same; ++k)
        same = after[k].face == before[i][k].face
               && after[k].feature.kind == before[i][k].feature.kind
               && after[k].feature.i == before[i][k].feature.i
               && after[k].feature.j == before[i][k].feature.j
               && after[k].weight == before[i][k].weight;
      for (const unsigned int f : candidates[i])
        if (same && !std::binary_search(old[i].begin(), old[i].end(), f))
          same = !faces_meet(slaves[i], f);
    }
    return Utilities::MPI::min(same ? 1 : 0, access->discretisation.comm) == 1;
  }



  template class ContactTerm<2>;
  template class ContactTerm<3>;
} // namespace sulcus
