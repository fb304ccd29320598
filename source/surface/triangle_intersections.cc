#include <sulcus/surface/triangle_intersections.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace sulcus
{
  std::vector<std::pair<unsigned int, unsigned int>>
  intersecting_triangle_pairs(
    const std::vector<dealii::Point<3>>            &points,
    const std::vector<std::array<unsigned int, 3>> &triangles)
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Box    = CGAL::Box_intersection_d::Box_with_handle_d<
      double,
      3,
      std::size_t,
      CGAL::Box_intersection_d::ID_EXPLICIT>;

    std::vector<Kernel::Triangle_3> cgal_triangles;
    std::vector<Box>                boxes;
    cgal_triangles.reserve(triangles.size());
    boxes.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i)
    {
      const auto P = [&](unsigned int v)
      {
        const auto &p = points[triangles[i][v]];
        return Kernel::Point_3(p[0], p[1], p[2]);
      };
      cgal_triangles.emplace_back(P(0), P(1), P(2));
      boxes.emplace_back(cgal_triangles.back().bbox(), i);
    }

    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    CGAL::box_self_intersection_d(
      boxes.begin(),
      boxes.end(),
      [&](const Box &a, const Box &b)
      {
        const auto &s = triangles[a.handle()], &r = triangles[b.handle()];
        for (const auto i : s)
          for (const auto j : r)
            if (i == j)
              return;
        if (CGAL::do_intersect(cgal_triangles[a.handle()],
                               cgal_triangles[b.handle()]))
          pairs.emplace_back(std::min(a.handle(), b.handle()),
                             std::max(a.handle(), b.handle()));
      });
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }
} // namespace sulcus
