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

    using Polygon = std::vector<dealii::Point<3>>;

    /**
     * The grid planes are shifted by an irrational fraction of the width
     * (2 - golden ratio): symmetric meshes put many points on the planes
     * through the origin, and a point on a plane changes cell with its last
     * bit (a different hull triangulation moves its projection by 1e-16),
     * which moves the cell's centre of area.
     */
    constexpr double grid_shift = 0.3819660112501051;

    /** The index of the grid line of width @p width below @p x. */
    long
    grid_line(const double x, const double width)
    {
      return static_cast<long>(std::floor(x / width - grid_shift));
    }

    /** The indices of the cell of width @p width that holds @p p. */
    std::array<long, 3>
    grid_index(const dealii::Point<3> &p, const double width)
    {
      return {{grid_line(p[0], width),
               grid_line(p[1], width),
               grid_line(p[2], width)}};
    }



    /**
     * The parts of the convex polygon @p poly below and above the plane
     * x_axis = @p at (either may be empty).
     */
    void
    split(const Polygon     &poly,
          const unsigned int axis,
          const double       at,
          Polygon           &below,
          Polygon           &above)
    {
      below.clear();
      above.clear();
      for (std::size_t k = 0; k < poly.size(); ++k)
      {
        const dealii::Point<3> &a = poly[k], &b = poly[(k + 1) % poly.size()];
        const double            da = a[axis] - at, db = b[axis] - at;
        if (da <= 0)
          below.push_back(a);
        if (da >= 0)
          above.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0))
        {
          const dealii::Point<3> x = a + (da / (da - db)) * (b - a);
          below.push_back(x);
          above.push_back(x);
        }
      }
    }

    /**
     * The pieces of the triangle @p t in the cells of the grid of width
     * @p h, by exact clipping along the grid planes (x, then y, then z).
     * The cells' areas and centres of area then depend only on the surface
     * the triangles cover, not on how it is triangulated: a flat face of a
     * convex hull with many coplanar points (a dent's floor) is split into
     * triangles differently as the last bits of the points change from one
     * machine's libm to another's.
     */
    void
    clip_to_cells(const Triangle &t, const double h, std::vector<Polygon> &out)
    {
      std::vector<Polygon> pieces{Polygon(t.begin(), t.end())}, next;
      Polygon              below, above;
      for (unsigned int axis = 0; axis < 3; ++axis)
      {
        next.clear();
        for (Polygon &piece : pieces)
        {
          double low = piece[0][axis], high = low;
          for (const auto &p : piece)
            low = std::min(low, p[axis]), high = std::max(high, p[axis]);
          Polygon rest = piece;
          for (long k = grid_line(low, h) + 1; (k + grid_shift) * h < high; ++k)
          {
            split(rest, axis, (k + grid_shift) * h, below, above);
            if (below.size() >= 3)
              next.push_back(below);
            rest.swap(above);
          }
          if (rest.size() >= 3)
            next.push_back(rest);
        }
        pieces.swap(next);
      }
      for (auto &piece : pieces)
        out.push_back(std::move(piece));
    }

    /** The area and the centre of area of the convex polygon @p poly. */
    std::pair<double, dealii::Point<3>>
    area_and_centre(const Polygon &poly)
    {
      double           area = 0;
      dealii::Point<3> centre;
      for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      {
        const double a
          = 0.5
            * cross_product_3d(poly[k] - poly[0], poly[k + 1] - poly[0]).norm();
        area += a;
        centre += (a / 3) * (poly[0] + poly[k] + poly[k + 1]);
      }
      if (area > 0)
        centre /= area;
      else
        centre = poly[0];
      return {area, centre};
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

    // The hull's area, clipped exactly to cells of width r/8, and the
    // surface's at the hull points nearest to its triangles' centroids,
    // gathered in the same cells: the sums then cost the same however
    // finely the hull is triangulated (a hull is full of long slivers),
    // and the hull's part does not depend on its triangulation at all.
    const double         h = 0.125 * radius;
    Cells                hull_cells(h), surface_cells(h);
    std::vector<Polygon> pieces;
    for (const Triangle &t : hull)
    {
      pieces.clear();
      clip_to_cells(t, h, pieces);
      for (const Polygon &piece : pieces)
      {
        const auto [a, centre] = area_and_centre(piece);
        if (a > 0)
          hull_cells.add(centre, a);
      }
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
