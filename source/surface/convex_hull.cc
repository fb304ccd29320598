#include <sulcus/surface/convex_hull.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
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



  namespace
  {
    /**
     * CGAL's hull of @p points as triangles. The Surface_mesh overload is
     * used because the triangle-soup overload of CGAL 5.5 (Debian 12) loses
     * vertices on thin, nearly flat hulls.
     */
    std::vector<std::array<dealii::Point<3>, 3>>
    cgal_hull(const std::vector<Kernel::Point_3> &points)
    {
      CGAL::Surface_mesh<Kernel::Point_3> hull;
      CGAL::convex_hull_3(points.begin(), points.end(), hull);
      std::vector<std::array<dealii::Point<3>, 3>> triangles;
      triangles.reserve(hull.number_of_faces());
      std::vector<dealii::Point<3>> corner;
      for (const auto f : hull.faces())
      {
        corner.clear();
        for (const auto v : CGAL::vertices_around_face(hull.halfedge(f), hull))
          corner.push_back(from_cgal(hull.point(v)));
        for (std::size_t k = 1; k + 1 < corner.size(); ++k)
          triangles.push_back({{corner[0], corner[k], corner[k + 1]}});
      }
      return triangles;
    }

    /**
     * The hull of points that all lie in one plane (a flat patch): CGAL's 3D
     * hull is not defined there, so the 2D hull in the plane is returned as
     * a fan, which has the patch's own area. Returns false, leaving
     * @p triangles alone, if the points are not coplanar; an empty fan if
     * they are collinear.
     */
    bool
    flat_hull(const std::vector<dealii::Point<3>>          &points,
              std::vector<std::array<dealii::Point<3>, 3>> &triangles)
    {
      const dealii::Point<3> &a = points[0];
      std::size_t             b = 0, c = 0;
      for (std::size_t i = 1; i < points.size(); ++i)
        if (points[i].distance_square(a) > points[b].distance_square(a))
          b = i;
      const dealii::Tensor<1, 3> ab = points[b] - a;
      dealii::Tensor<1, 3>       normal;
      for (std::size_t i = 1; i < points.size(); ++i)
      {
        const auto n = dealii::cross_product_3d(ab, points[i] - a);
        if (n.norm() > normal.norm())
        {
          normal = n;
          c      = i;
        }
      }
      const double extent = std::sqrt(points[b].distance_square(a));
      if (c == 0 || normal.norm() <= 1e-14 * extent * extent)
        return true; // collinear: no area
      normal /= normal.norm();
      for (const auto &p : points)
        if (std::abs(normal * (p - a)) > 1e-12 * extent)
          return false;
      const dealii::Tensor<1, 3>   u = ab / ab.norm();
      const dealii::Tensor<1, 3>   v = dealii::cross_product_3d(normal, u);
      std::vector<Kernel::Point_2> in, out;
      for (const auto &p : points)
        in.emplace_back(u * (p - a), v * (p - a));
      CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
      const auto lift = [&](const Kernel::Point_2 &q)
      {
        return dealii::Point<3>(a + CGAL::to_double(q.x()) * u
                                + CGAL::to_double(q.y()) * v);
      };
      for (std::size_t k = 1; k + 1 < out.size(); ++k)
        triangles.push_back({{lift(out[0]), lift(out[k]), lift(out[k + 1])}});
      return true;
    }
  } // namespace



  std::vector<std::array<dealii::Point<3>, 3>>
  convex_hull_triangles(const std::vector<dealii::Point<3>> &points)
  {
    std::vector<std::array<dealii::Point<3>, 3>> flat;
    if (points.empty() || flat_hull(points, flat))
      return flat;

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
    // The filter needs a solid inner polytope; if the extreme points are
    // coplanar (a shallow open patch), every point stays a candidate.
    std::vector<dealii::Point<3>> inner_points;
    for (const unsigned int p : extreme)
      inner_points.push_back(points[p]);
    std::vector<std::array<dealii::Point<3>, 3>>         inner_flat;
    std::vector<std::pair<dealii::Tensor<1, 3>, double>> planes;
    if (!flat_hull(inner_points, inner_flat))
    {
      std::vector<Kernel::Point_3> inner;
      for (const auto &p : inner_points)
        inner.push_back(to_cgal(p));
      for (const auto &t : cgal_hull(inner))
      {
        dealii::Tensor<1, 3> n
          = dealii::cross_product_3d(t[1] - t[0], t[2] - t[0]);
        if (n.norm() == 0)
          continue;
        n /= n.norm();
        planes.emplace_back(n, n * t[0]);
      }
    }
    double largest_norm = 0;
    for (const auto &p : points)
      largest_norm = std::max(largest_norm, p.norm());
    const double                 tolerance = 1e-9 * (1 + largest_norm);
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

    return cgal_hull(candidates);
  }



  double
  area_of_triangles(const std::vector<std::array<dealii::Point<3>, 3>> &t)
  {
    double area = 0;
    for (const auto &c : t)
      area += 0.5 * dealii::cross_product_3d(c[1] - c[0], c[2] - c[0]).norm();
    return area;
  }



  double
  convex_hull_area(const std::vector<dealii::Point<3>> &points)
  {
    return area_of_triangles(convex_hull_triangles(points));
  }



  namespace
  {
    using HullTriangles = std::vector<Kernel::Triangle_3>;
    using HullPrimitive
      = CGAL::AABB_triangle_primitive<Kernel, HullTriangles::const_iterator>;
    using HullTreeType
      = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, HullPrimitive>>;

    /** The hull's triangles in CGAL form and an AABB tree over them. */
    struct HullTree
    {
      explicit HullTree(
        const std::vector<std::array<dealii::Point<3>, 3>> &hull)
      {
        triangles.reserve(hull.size());
        for (const auto &t : hull)
          triangles.emplace_back(to_cgal(t[0]), to_cgal(t[1]), to_cgal(t[2]));
        if (!triangles.empty())
          tree.insert(triangles.cbegin(), triangles.cend());
      }

      HullTriangles triangles;
      HullTreeType  tree;
    };
  } // namespace



  HullProjection
  project_onto_hull(const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                    const std::vector<dealii::Point<3>>                &queries)
  {
    const HullTree hull_tree(hull);
    HullProjection result;
    if (hull_tree.triangles.empty())
      return result;
    result.points.reserve(queries.size());
    result.faces.reserve(queries.size());
    for (const auto &q : queries)
    {
      const auto [point, face]
        = hull_tree.tree.closest_point_and_primitive(to_cgal(q));
      result.points.push_back(from_cgal(point));
      result.faces.push_back(
        static_cast<unsigned int>(face - hull_tree.triangles.cbegin()));
    }
    return result;
  }



  std::vector<double>
  distance_to_hull(const std::vector<std::array<dealii::Point<3>, 3>> &hull,
                   const std::vector<dealii::Point<3>>                &queries)
  {
    const HullTree      hull_tree(hull);
    const auto         &triangles = hull_tree.triangles;
    const auto         &tree      = hull_tree.tree;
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
