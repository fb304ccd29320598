#include <sulcus/geometry/convex_hull.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <unordered_set>

namespace sulcus
{
  namespace
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

    Kernel::Point_3
    to_cgal(const dealii::Point<3> &p)
    {
      return {p[0], p[1], p[2]};
    }

    dealii::Point<3>
    from_cgal(const Kernel::Point_3 &p)
    {
      return {CGAL::to_double(p.x()),
              CGAL::to_double(p.y()),
              CGAL::to_double(p.z())};
    }
  } // namespace



  std::vector<std::array<dealii::Point<3>, 3>>
  convex_hull_triangles(const std::vector<dealii::Point<3>> &points)
  {
    // Akl-Toussaint: the points extreme along 26 directions span a polytope
    // inside the hull; points strictly inside it cannot be hull vertices.
    // On brain surfaces this discards most points before the hull is built.
    std::vector<unsigned int> extreme;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k)
        {
          if (i == 0 && j == 0 && k == 0)
            continue;
          const dealii::Tensor<1, 3> d({double(i), double(j), double(k)});
          unsigned int               best = 0;
          for (unsigned int p = 1; p < points.size(); ++p)
            if (points[p] * d > points[best] * d)
              best = p;
          extreme.push_back(best);
        }
    std::vector<Kernel::Point_3> inner_points;
    for (const unsigned int p : extreme)
      inner_points.push_back(to_cgal(points[p]));
    std::vector<Kernel::Point_3>            inner_vertices;
    std::vector<std::array<std::size_t, 3>> inner_faces;
    CGAL::convex_hull_3(inner_points.begin(),
                        inner_points.end(),
                        inner_vertices,
                        inner_faces);
    std::vector<std::pair<dealii::Tensor<1, 3>, double>> planes;
    for (const auto &f : inner_faces)
    {
      const dealii::Point<3> a = from_cgal(inner_vertices[f[0]]),
                             b = from_cgal(inner_vertices[f[1]]),
                             c = from_cgal(inner_vertices[f[2]]);
      dealii::Tensor<1, 3> n   = dealii::cross_product_3d(b - a, c - a);
      if (n.norm() == 0)
        continue;
      n /= n.norm();
      planes.emplace_back(n, n * a);
    }
    const auto                   box       = std::minmax_element(points.begin(),
                                         points.end(),
                                         [](const auto &x, const auto &y)
                                         { return x.norm() < y.norm(); });
    const double                 tolerance = 1e-9 * (1 + box.second->norm());
    std::vector<Kernel::Point_3> candidates;
    for (const auto &p : points)
    {
      bool inside = planes.size() >= 4;
      for (const auto &[n, offset] : planes)
        if (n * p > offset - tolerance)
        {
          inside = false;
          break;
        }
      if (!inside)
        candidates.push_back(to_cgal(p));
    }

    std::vector<Kernel::Point_3>            vertices;
    std::vector<std::array<std::size_t, 3>> faces;
    CGAL::convex_hull_3(candidates.begin(), candidates.end(), vertices, faces);
    std::vector<std::array<dealii::Point<3>, 3>> triangles;
    triangles.reserve(faces.size());
    for (const auto &f : faces)
      triangles.push_back({{from_cgal(vertices[f[0]]),
                            from_cgal(vertices[f[1]]),
                            from_cgal(vertices[f[2]])}});
    return triangles;
  }



  double
  convex_hull_area(const std::vector<dealii::Point<3>> &points)
  {
    double area = 0;
    for (const auto &t : convex_hull_triangles(points))
      area += 0.5 * dealii::cross_product_3d(t[1] - t[0], t[2] - t[0]).norm();
    return area;
  }



  std::vector<double>
  distance_to_hull(const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                   const std::vector<dealii::Point<3>>                &queries)
  {
    using Triangles = std::vector<Kernel::Triangle_3>;
    using Primitive
      = CGAL::AABB_triangle_primitive<Kernel, Triangles::iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
    Triangles triangles;
    triangles.reserve(hull.size());
    for (const auto &t : hull)
      triangles.emplace_back(to_cgal(t[0]), to_cgal(t[1]), to_cgal(t[2]));
    Tree                tree(triangles.begin(), triangles.end());
    std::vector<double> d(queries.size());
    if (triangles.empty())
      return d;
    // Points that are hull vertices are at depth 0; on convex parts of a
    // surface that is most of them, and it is an exact test since the hull
    // keeps the input coordinates.
    const auto hash = [](const dealii::Point<3> &p)
    {
      std::size_t h = 0;
      for (unsigned int d = 0; d < 3; ++d)
        h = h * 1000003u ^ std::hash<double>()(p[d]);
      return h;
    };
    std::unordered_set<dealii::Point<3>, decltype(hash)> corners(
      3 * hull.size(), hash);
    for (const auto &t : hull)
      corners.insert(t.begin(), t.end());

    // Consecutive vertices of a mesh are mostly close to each other, so the
    // previous answer is a good hint that prunes the tree search.
    Kernel::Point_3 hint = triangles[0][0];
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
      if (corners.count(queries[i]))
        continue;
      const Kernel::Point_3 q = to_cgal(queries[i]);
      hint                    = tree.closest_point(q, hint);
      d[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(q, hint)));
    }
    return d;
  }
} // namespace sulcus
