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
  namespace
  {
    bool
    on_segment(const dealii::Point<2> &a,
               const dealii::Point<2> &b,
               const dealii::Point<2> &p)
    {
      return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0])
             && std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
    }

  } // namespace



  double
  orientation(const dealii::Point<2> &a,
              const dealii::Point<2> &b,
              const dealii::Point<2> &c)
  {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }



  bool
  segments_meet(const dealii::Point<2> &a,
                const dealii::Point<2> &b,
                const dealii::Point<2> &c,
                const dealii::Point<2> &d)
  {
    const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0))
        && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
      return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d))
           || (o3 == 0 && on_segment(c, d, a))
           || (o4 == 0 && on_segment(c, d, b));
  }



  bool
  triangles_meet(const std::array<dealii::Point<3>, 3> &t,
                 const std::array<dealii::Point<3>, 3> &s)
  {
    using Kernel       = CGAL::Exact_predicates_inexact_constructions_kernel;
    const auto to_cgal = [](const dealii::Point<3> &p)
    { return Kernel::Point_3(p[0], p[1], p[2]); };
    const auto triangle = [&](const std::array<dealii::Point<3>, 3> &x)
    { return Kernel::Triangle_3(to_cgal(x[0]), to_cgal(x[1]), to_cgal(x[2])); };
    return CGAL::do_intersect(triangle(t), triangle(s));
  }
} // namespace sulcus
