#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <sulcus/geometry/surface_distance.h>

#include <algorithm>
#include <limits>
#include <numeric>

namespace sulcus
{
  namespace
  {
    /** Faces per leaf of the hierarchy. */
    constexpr unsigned int leaf_size = 4;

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

    template <int dim, std::size_t n_vertices>
    Point<dim>
    centroid(const std::array<Point<dim>, n_vertices> &s)
    {
      Point<dim> c;
      for (const auto &v : s)
        c += v / double(n_vertices);
      return c;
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
              if (simplex_normal(s) * (centroid(s) - inside) < 0.)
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
    for (unsigned int i = 0; i < faces.size(); ++i)
      outward_normals[i] = simplex_normal(faces[i]);
    order.resize(faces.size());
    std::iota(order.begin(), order.end(), 0u);
    nodes.clear();
    if (faces.empty())
      return;
    nodes.reserve(2 * (faces.size() / leaf_size + 1));
    nodes.emplace_back();
    build(0, 0, faces.size());
    nodes.shrink_to_fit();
  }



  template <int dim>
  void
  SurfaceDistance<dim>::build(const unsigned int n,
                              const unsigned int begin,
                              const unsigned int end)
  {
    Point<dim> lo = faces[order[begin]][0], hi = lo;
    Point<dim> centre_lo, centre_hi;
    for (unsigned int i = begin; i < end; ++i)
    {
      const Point<dim> c = centroid(faces[order[i]]);
      for (unsigned int d = 0; d < dim; ++d)
      {
        centre_lo[d] = i == begin ? c[d] : std::min(centre_lo[d], c[d]);
        centre_hi[d] = i == begin ? c[d] : std::max(centre_hi[d], c[d]);
      }
      for (const auto &v : faces[order[i]])
        for (unsigned int d = 0; d < dim; ++d)
        {
          lo[d] = std::min(lo[d], v[d]);
          hi[d] = std::max(hi[d], v[d]);
        }
    }
    nodes[n].lo = lo;
    nodes[n].hi = hi;
    if (end - begin <= leaf_size)
    {
      nodes[n].first = begin;
      nodes[n].count = end - begin;
      return;
    }

    // Split at the median centroid along the longest axis of the centroids:
    // the halves have equal counts, so the depth is log2 of the faces
    // whatever their distribution.
    unsigned int axis = 0;
    for (unsigned int d = 1; d < dim; ++d)
      if (centre_hi[d] - centre_lo[d] > centre_hi[axis] - centre_lo[axis])
        axis = d;
    const unsigned int middle = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin,
                     order.begin() + middle,
                     order.begin() + end,
                     [&](const unsigned int a, const unsigned int b) {
                       return centroid(faces[a])[axis]
                              < centroid(faces[b])[axis];
                     });
    const unsigned int children = nodes.size();
    nodes[n].first              = children;
    nodes.resize(children + 2);
    build(children, begin, middle);
    build(children + 1, middle, end);
  }



  template <int dim>
  template <typename Predicate>
  std::size_t
  SurfaceDistance<dim>::nearest(const Point<dim> &p,
                                const Predicate  &accept,
                                Point<dim>       &closest,
                                double           &best) const
  {
    const auto box_distance_square = [&](const Node &node)
    {
      double d2 = 0.;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const double out = std::max({node.lo[d] - p[d], p[d] - node.hi[d], 0.});
        d2 += out * out;
      }
      return d2;
    };

    double      best_square = std::numeric_limits<double>::max();
    std::size_t best_i      = faces.size();
    // Depth-first, nearer child first; the stack holds at most one entry
    // per level of the balanced hierarchy (at most 33 levels for 2^32
    // faces).
    std::array<std::pair<unsigned int, double>, 64> stack;
    unsigned int                                    top = 0;
    if (!nodes.empty())
      stack[top++] = {0u, box_distance_square(nodes[0])};
    while (top > 0)
    {
      const auto [n, box_square] = stack[--top];
      if (!(box_square <= best_square))
        continue;
      const Node &node = nodes[n];
      if (node.count > 0)
      {
        for (unsigned int i = node.first; i < node.first + node.count; ++i)
          if (accept(order[i]))
          {
            const Point<dim> x = closest_on_simplex(p, faces[order[i]]);
            const double     d = (p - x).norm_square();
            // Among equally near faces the first given wins, whatever the
            // order of the hierarchy (points on a symmetry plane of the
            // surface, on an edge or at a vertex are equally near to
            // several).
            if (d < best_square || (d == best_square && order[i] < best_i))
            {
              best_square = d;
              best_i      = order[i];
              closest     = x;
            }
          }
        continue;
      }
      const double near = box_distance_square(nodes[node.first]);
      const double far  = box_distance_square(nodes[node.first + 1]);
      AssertIndexRange(top + 1, stack.size());
      if (near <= far)
      {
        stack[top++] = {node.first + 1, far};
        stack[top++] = {node.first, near};
      }
      else
      {
        stack[top++] = {node.first, near};
        stack[top++] = {node.first + 1, far};
      }
    }
    best = std::sqrt(best_square);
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
