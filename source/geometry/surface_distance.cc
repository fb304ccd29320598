#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <sulcus/geometry/surface_distance.h>

#include <iterator>
#include <limits>

namespace sulcus
{
  namespace bg  = boost::geometry;
  namespace bgi = boost::geometry::index;

  namespace
  {
    /** Closest point to @p p on the segment [a, b]. */
    Point<2>
    closest_on_simplex(const Point<2> &p, const std::array<Point<2>, 2> &s)
    {
      const Tensor<1, 2> ab = s[1] - s[0];
      const double       l2 = ab.norm_square();
      double             t  = l2 > 0. ? ((p - s[0]) * ab) / l2 : 0.;
      t                     = std::max(0., std::min(1., t));
      return s[0] + t * ab;
    }

    /**
     * Closest point to @p p on the triangle (a, b, c), by the Voronoi
     * regions of its vertices, edges and face (Ericson, Real-Time Collision
     * Detection, §5.1.5).
     */
    Point<3>
    closest_on_simplex(const Point<3> &p, const std::array<Point<3>, 3> &s)
    {
      const Point<3> &a = s[0], &b = s[1], &c = s[2];
      const auto      ab = b - a, ac = c - a, ap = p - a;
      const double    d1 = ab * ap, d2 = ac * ap;
      if (d1 <= 0. && d2 <= 0.)
        return a;
      const auto   bp = p - b;
      const double d3 = ab * bp, d4 = ac * bp;
      if (d3 >= 0. && d4 <= d3)
        return b;
      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0. && d1 >= 0. && d3 <= 0.)
        return a + (d1 / (d1 - d3)) * ab;
      const auto   cp = p - c;
      const double d5 = ab * cp, d6 = ac * cp;
      if (d6 >= 0. && d5 <= d6)
        return c;
      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0. && d2 >= 0. && d6 <= 0.)
        return a + (d2 / (d2 - d6)) * ac;
      const double va = d3 * d6 - d5 * d4;
      if (va <= 0. && (d4 - d3) >= 0. && (d5 - d6) >= 0.)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
      const double denom = 1. / (va + vb + vc);
      return a + (vb * denom) * ab + (vc * denom) * ac;
    }

    Tensor<1, 2>
    simplex_normal(const std::array<Point<2>, 2> &s)
    {
      const Tensor<1, 2> t = s[1] - s[0];
      Tensor<1, 2>       n;
      n[0] = t[1];
      n[1] = -t[0];
      return n / n.norm();
    }

    Tensor<1, 3>
    simplex_normal(const std::array<Point<3>, 3> &s)
    {
      const Tensor<1, 3> n = cross_product_3d(s[1] - s[0], s[2] - s[0]);
      return n / n.norm();
    }
  } // namespace



  template <int dim>
  typename SurfaceDistance<dim>::BoostPoint
  SurfaceDistance<dim>::to_boost(const Point<dim> &p)
  {
    BoostPoint q;
    bg::set<0>(q, p[0]);
    bg::set<1>(q, p[1]);
    if constexpr (dim == 3)
      bg::set<dim - 1>(q, p[dim - 1]);
    return q;
  }



  template <int dim>
  void
  SurfaceDistance<dim>::reinit(const Triangulation<dim>           &tria,
                               const std::set<types::boundary_id> &ids)
  {
    // Flatten the local faces' vertex coordinates, oriented outwards, and
    // gather them from all ranks.
    std::vector<double> local;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && ids.count(cell->face(f)->boundary_id()) > 0)
          {
            const auto                               face = cell->face(f);
            std::vector<std::array<Point<dim>, dim>> pieces;
            if constexpr (dim == 2)
              pieces.push_back({{face->vertex(0), face->vertex(1)}});
            else
            {
              // deal.II's quad vertex order is lexicographic: 0 1 / 2 3.
              pieces.push_back(
                {{face->vertex(0), face->vertex(1), face->vertex(3)}});
              pieces.push_back(
                {{face->vertex(0), face->vertex(3), face->vertex(2)}});
            }
            const Point<dim> inside = cell->center();
            for (auto &s : pieces)
            {
              Point<dim> mid;
              for (const auto &v : s)
                mid += v / double(dim);
              if (simplex_normal(s) * (mid - inside) < 0.)
                std::swap(s[0], s[1]);
              for (const auto &v : s)
                for (unsigned int d = 0; d < dim; ++d)
                  local.push_back(v[d]);
            }
          }

    std::vector<double> all = local;
    if (const auto *ptria
        = dynamic_cast<const parallel::TriangulationBase<dim> *>(&tria))
    {
      const auto gathered
        = Utilities::MPI::all_gather(ptria->get_communicator(), local);
      all.clear();
      for (const auto &g : gathered)
        all.insert(all.end(), g.begin(), g.end());
    }

    const unsigned int                       per_simplex = dim * dim;
    std::vector<std::array<Point<dim>, dim>> simplices(all.size()
                                                       / per_simplex);
    for (unsigned int i = 0; i < simplices.size(); ++i)
      for (unsigned int v = 0; v < dim; ++v)
        for (unsigned int d = 0; d < dim; ++d)
          simplices[i][v][d] = all[i * per_simplex + v * dim + d];
    reinit(simplices);
  }



  template <int dim>
  void
  SurfaceDistance<dim>::reinit(
    const std::vector<std::array<Point<dim>, dim>> &simplices)
  {
    faces = simplices;
    outward_normals.resize(faces.size());
    std::vector<Value> boxes;
    boxes.reserve(faces.size());
    for (unsigned int i = 0; i < faces.size(); ++i)
    {
      outward_normals[i] = simplex_normal(faces[i]);
      Point<dim> lo = faces[i][0], hi = faces[i][0];
      for (unsigned int v = 1; v < dim; ++v)
        for (unsigned int d = 0; d < dim; ++d)
        {
          lo[d] = std::min(lo[d], faces[i][v][d]);
          hi[d] = std::max(hi[d], faces[i][v][d]);
        }
      boxes.emplace_back(Box(to_boost(lo), to_boost(hi)), i);
    }
    // Packing constructor: a balanced tree in O(n log n).
    tree = decltype(tree)(boxes.begin(), boxes.end());
  }



  template <int dim>
  template <typename Predicate>
  std::size_t
  SurfaceDistance<dim>::nearest(const Point<dim> &p,
                                const Predicate  &accept,
                                Point<dim>       &closest,
                                double           &best) const
  {
    const BoostPoint q = to_boost(p);

    // Ask the tree for the k nearest boxes; the nearest face is among them
    // once the k-th box is farther than the best exact distance found.
    // (A single query for all boxes would sort the whole tree per point.)
    best                      = std::numeric_limits<double>::max();
    std::size_t        best_i = faces.size();
    std::vector<Value> candidates;
    for (std::size_t k = 8;; k *= 4)
    {
      candidates.clear();
      tree.query(bgi::nearest(q, static_cast<unsigned int>(k)),
                 std::back_inserter(candidates));
      double farthest_box = 0.;
      for (const auto &c : candidates)
      {
        farthest_box = std::max(farthest_box, bg::distance(q, c.first));
        if (!accept(c.second))
          continue;
        const Point<dim> x = closest_on_simplex(p, faces[c.second]);
        const double     d = p.distance(x);
        if (d < best)
        {
          best    = d;
          best_i  = c.second;
          closest = x;
        }
      }
      if (candidates.size() < k || best <= farthest_box)
        break;
    }
    return best_i;
  }



  template <int dim>
  double
  SurfaceDistance<dim>::distance(const Point<dim> &p,
                                 Tensor<1, dim>   *direction) const
  {
    Point<dim>        closest;
    double            best = 0.;
    const std::size_t i    = nearest(
      p, [](std::size_t) { return true; }, closest, best);
    if (direction != nullptr)
    {
      const double scale
        = faces.empty() ? 1. : faces[i][0].distance(faces[i][1]);
      if (best > 1e-12 * scale)
        *direction = (closest - p) / best;
      else
        *direction = outward_normals[i];
    }
    return best;
  }



  template <int dim>
  Point<dim>
  SurfaceDistance<dim>::closest_point(const Point<dim>     &p,
                                      const Tensor<1, dim> &facing) const
  {
    Point<dim> closest;
    double     best = 0.;
    if (nearest(
          p,
          [&](std::size_t i) { return outward_normals[i] * facing > 0.; },
          closest,
          best)
        == faces.size())
      return closest_point(p);
    return closest;
  }



  template <int dim>
  Tensor<1, dim>
  SurfaceDistance<dim>::normal_near(const Point<dim> &p) const
  {
    Point<dim> closest;
    double     best = 0.;
    return outward_normals[nearest(
      p, [](std::size_t) { return true; }, closest, best)];
  }



  template <int dim>
  std::size_t
  SurfaceDistance<dim>::nearest_simplex(const Point<dim> &p,
                                        Point<dim>       &closest) const
  {
    double best = 0.;
    return nearest(
      p, [](std::size_t) { return true; }, closest, best);
  }



  template <int dim>
  Point<dim>
  SurfaceDistance<dim>::closest_point(const Point<dim> &p) const
  {
    Tensor<1, dim> direction;
    const double   d = distance(p, &direction);
    return p + d * direction;
  }



  template <int dim>
  std::size_t
  SurfaceDistance<dim>::n_simplices() const
  {
    return faces.size();
  }



  template <int dim>
  const std::vector<std::array<Point<dim>, dim>> &
  SurfaceDistance<dim>::simplices() const
  {
    return faces;
  }



  template class SurfaceDistance<2>;
  template class SurfaceDistance<3>;
} // namespace sulcus
