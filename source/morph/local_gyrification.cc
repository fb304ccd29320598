#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/local_gyrification.h>
#include <sulcus/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace sulcus
{
  namespace
  {
    using Triangle = std::array<dealii::Point<3>, 3>;

    /**
     * Split @p t at the midpoint of its longest edge until every edge is
     * below @p h. Unlike 1-to-4 subdivision, a sliver of length L becomes
     * about L / h pieces, not (L / h)²: convex hulls of dense meshes are
     * full of slivers.
     */
    void
    subdivide(const Triangle &t, const double h, std::vector<Triangle> &out)
    {
      unsigned int longest = 0;
      double       length  = 0;
      for (unsigned int e = 0; e < 3; ++e)
        if (t[e].distance(t[(e + 1) % 3]) > length)
          length = t[e].distance(t[(e + 1) % 3]), longest = e;
      if (length <= h)
      {
        out.push_back(t);
        return;
      }
      const dealii::Point<3> &a = t[longest], &b = t[(longest + 1) % 3],
                             &c = t[(longest + 2) % 3];
      const dealii::Point<3> m  = 0.5 * (a + b);
      subdivide(Triangle{{a, m, c}}, h, out);
      subdivide(Triangle{{m, b, c}}, h, out);
    }



    double
    area(const Triangle &t)
    {
      return 0.5 * cross_product_3d(t[1] - t[0], t[2] - t[0]).norm();
    }

    /** The indices of the cell of width @p width that holds @p p. */
    std::array<long, 3>
    grid_index(const dealii::Point<3> &p, const double width)
    {
      return {{static_cast<long>(std::floor(p[0] / width)),
               static_cast<long>(std::floor(p[1] / width)),
               static_cast<long>(std::floor(p[2] / width))}};
    }



    /** Three cell indices in one key, 21 bits each. */
    long
    pack(const std::array<long, 3> &i)
    {
      const auto part = [](const long x)
      { return static_cast<long>(static_cast<unsigned long>(x) & 0x1FFFFF); };
      return (part(i[0]) << 42) | (part(i[1]) << 21) | part(i[2]);
    }



    /**
     * Weighted points in buckets of width r, so that the points within r
     * of a query are in the 27 buckets around it.
     */
    class Buckets
    {
    public:
      explicit Buckets(const double r)
          : width(r)
      {
      }

      void
      add(const dealii::Point<3> &p, const double weight)
      {
        cells[key(p)].push_back({p, weight});
      }

      /** Σ w(|p − q|) weight over the points near @p q. */
      double
      sum(const dealii::Point<3> &q) const
      {
        double       total  = 0;
        const double r2     = width * width;
        const auto   centre = index(q);
        for (long i = -1; i <= 1; ++i)
          for (long j = -1; j <= 1; ++j)
            for (long k = -1; k <= 1; ++k)
            {
              const auto it = cells.find(
                pack({{centre[0] + i, centre[1] + j, centre[2] + k}}));
              if (it == cells.end())
                continue;
              for (const auto &[p, weight] : it->second)
              {
                const double d2 = p.distance_square(q);
                if (d2 < r2)
                {
                  const double s = 1 - d2 / r2;
                  total += s * s * weight;
                }
              }
            }
        return total;
      }

    private:
      std::array<long, 3>
      index(const dealii::Point<3> &p) const
      {
        return grid_index(p, width);
      }

      long
      key(const dealii::Point<3> &p) const
      {
        return pack(index(p));
      }

      double width;
      std::unordered_map<long, std::vector<std::pair<dealii::Point<3>, double>>>
        cells;
    };

    /**
     * Weighted points gathered in cells of width @p h: per cell the total
     * weight at its centre of weight.
     */
    class Cells
    {
    public:
      explicit Cells(const double h)
          : width(h)
      {
      }

      void
      add(const dealii::Point<3> &p, const double weight)
      {
        auto &[sum, moment] = cells[key(p)];
        sum += weight;
        moment += weight * p;
      }

      long
      key(const dealii::Point<3> &p) const
      {
        return pack(grid_index(p, width));
      }

      /** The centre of weight of @p cell, or @p fallback if it is empty. */
      dealii::Point<3>
      centre(const long cell, const dealii::Point<3> &fallback) const
      {
        const auto it = cells.find(cell);
        if (it == cells.end() || !(it->second.first > 0))
          return fallback;
        return dealii::Point<3>(it->second.second / it->second.first);
      }

      void
      into(Buckets &buckets) const
      {
        for (const auto &[cell, entry] : cells)
          if (entry.first > 0)
            buckets.add(dealii::Point<3>(entry.second / entry.first),
                        entry.first);
      }

    private:
      double                                                            width;
      std::unordered_map<long, std::pair<double, dealii::Tensor<1, 3>>> cells;
    };
  } // namespace



  LocalGyrification
  local_gyrification(const TriangleMesh          &mesh,
                     const std::vector<Triangle> &hull,
                     const double                 radius)
  {
    const auto        start = Clock::now();
    LocalGyrification result;
    result.radius = radius;
    result.vertex.assign(mesh.n_vertices(), 1.);
    if (hull.empty() || !(radius > 0))
      return result;

    // The hull's area, and the surface's at the hull points nearest to its
    // triangles' centroids, gathered in cells of width r/8: the sums then
    // cost the same however finely the hull is triangulated (a hull is
    // full of long slivers, which the subdivision cuts into many pieces).
    const double h = 0.125 * radius;
    Cells        hull_cells(h), surface_cells(h);
    for (const Triangle &t : hull)
    {
      std::vector<Triangle> fine;
      subdivide(t, h, fine);
      for (const Triangle &f : fine)
        hull_cells.add((f[0] + f[1] + f[2]) / 3., area(f));
    }
    std::vector<dealii::Point<3>> centroids;
    centroids.reserve(mesh.n_faces());
    for (const auto &f : mesh.triangles())
      centroids.push_back(
        (mesh.vertex(f[0]) + mesh.vertex(f[1]) + mesh.vertex(f[2])) / 3.);
    const HullProjection on_hull = project_onto_hull(hull, centroids);
    for (unsigned int f = 0; f < mesh.n_faces(); ++f)
      surface_cells.add(on_hull.points[f],
                        0.5 * mesh.face_area_normal(f).norm());

    Buckets hull_area(radius), surface_area(radius);
    hull_cells.into(hull_area);
    surface_cells.into(surface_area);
    const auto lgi = [&](const dealii::Point<3> &p)
    { return surface_area.sum(p) / hull_area.sum(p); };
    // Each vertex takes the value of the cell of its hull point (computed
    // once per cell), at the cell's centre of area.
    std::unordered_map<long, double> at_cell;
    const HullProjection vertices = project_onto_hull(hull, mesh.vertices());
    for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
    {
      const dealii::Point<3> &p    = vertices.points[v];
      const long              cell = hull_cells.key(p);
      auto                    it   = at_cell.find(cell);
      if (it == at_cell.end())
        it = at_cell.emplace(cell, lgi(hull_cells.centre(cell, p))).first;
      result.vertex[v] = it->second;
    }
    result.seconds = seconds_since(start);
    return result;
  }
} // namespace sulcus
