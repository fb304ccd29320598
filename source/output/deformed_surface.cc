#include <deal.II/base/mpi.h>

#include <sulcus/geometry/outward_face.h>
#include <sulcus/output/deformed_surface.h>
#include <sulcus/surface/convex_hull.h>
#include <sulcus/surface/surface_writer.h>
#include <sulcus/surface/triangle_intersections.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    /** Twice the signed area of the triangle (a, b, c). */

    /** The two triangles (as index triples) of a deal.II quad face. */
    std::array<std::array<unsigned int, 3>, 2>
    split(const std::array<unsigned int, 4> &q)
    {
      return {{{{q[0], q[1], q[3]}}, {{q[0], q[3], q[2]}}}};
    }

    double
    hull_measure(const std::vector<Point<2>> &points)
    {
      // Andrew's monotone chain.
      std::vector<Point<2>> p = points;
      std::sort(p.begin(),
                p.end(),
                [](const Point<2> &a, const Point<2> &b)
                { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
      if (p.size() < 3)
        return 0.;
      std::vector<Point<2>> h(2 * p.size());
      std::size_t           k = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
      {
        while (k >= 2 && orientation(h[k - 2], h[k - 1], p[i]) <= 0)
          --k;
        h[k++] = p[i];
      }
      for (std::size_t i = p.size() - 1, lower = k + 1; i > 0; --i)
      {
        while (k >= lower && orientation(h[k - 2], h[k - 1], p[i - 1]) <= 0)
          --k;
        h[k++] = p[i - 1];
      }
      double perimeter = 0.;
      for (std::size_t i = 0; i + 1 < k; ++i)
        perimeter += h[i].distance(h[i + 1]);
      return perimeter;
    }

    double
    hull_measure(const std::vector<Point<3>> &points)
    {
      return convex_hull_area(points);
    }
  } // namespace



  template <int dim>
  void
  DeformedSurface<dim>::gather(const DoFHandler<dim>               &dof_handler,
                               const TrilinosWrappers::MPI::Vector &ghosted_u,
                               const std::set<types::boundary_id>  &ids)
  {
    constexpr unsigned int               nv = (dim == 2 ? 2 : 4);
    std::vector<types::global_dof_index> local_keys;
    std::vector<double>                  coords;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && ids.count(cell->face(f)->boundary_id()) > 0)
          {
            const auto face = cell->face(f);
            for (const unsigned int v : outward_face_vertices(cell, f))
            {
              local_keys.push_back(face->vertex_dof_index(v, 0));
              for (unsigned int c = 0; c < dim; ++c)
                coords.push_back(face->vertex(v)[c]
                                 + ghosted_u(face->vertex_dof_index(v, c)));
            }
          }

    const auto gathered
      = Utilities::MPI::gather(dof_handler.get_communicator(),
                               std::make_pair(local_keys, coords),
                               0);
    points.clear();
    keys.clear();
    faces.clear();
    std::map<types::global_dof_index, unsigned int> index;
    for (const auto &[rank_keys, rank_coords] : gathered)
      for (std::size_t i = 0; i < rank_keys.size(); i += nv)
      {
        std::array<unsigned int, nv> face;
        for (unsigned int v = 0; v < nv; ++v)
        {
          const auto [it, inserted]
            = index.emplace(rank_keys[i + v], points.size());
          if (inserted)
          {
            Point<dim> p;
            for (unsigned int c = 0; c < dim; ++c)
              p[c] = rank_coords[(i + v) * dim + c];
            points.push_back(p);
            keys.push_back(rank_keys[i + v]);
          }
          face[v] = it->second;
        }
        faces.push_back(face);
      }
  }



  template <int dim>
  std::vector<std::array<Point<dim>, dim>>
  DeformedSurface<dim>::simplices() const
  {
    std::vector<std::array<Point<dim>, dim>> result;
    for (const auto &f : faces)
      if constexpr (dim == 2)
        result.push_back({{points[f[0]], points[f[1]]}});
      else
        for (const auto &t : split(f))
          result.push_back({{points[t[0]], points[t[1]], points[t[2]]}});
    return result;
  }



  template <int dim>
  double
  DeformedSurface<dim>::measure() const
  {
    double sum = 0.;
    for (const auto &f : faces)
      if constexpr (dim == 2)
        sum += points[f[0]].distance(points[f[1]]);
      else
        for (const auto &t : split(f))
          sum += 0.5
                 * cross_product_3d(points[t[1]] - points[t[0]],
                                    points[t[2]] - points[t[0]])
                     .norm();
    return sum;
  }



  template <int dim>
  double
  DeformedSurface<dim>::convex_hull_measure() const
  {
    return hull_measure(points);
  }



  template <int dim>
  double
  DeformedSurface<dim>::mirrored_convex_hull_measure(
    const unsigned int axis,
    const double       position) const
  {
    std::vector<Point<dim>> both = points;
    for (const auto &p : points)
    {
      Point<dim> q = p;
      q[axis]      = 2. * position - p[axis];
      both.push_back(q);
    }
    return hull_measure(both);
  }



  template <int dim>
  unsigned int
  DeformedSurface<dim>::count_self_intersections() const
  {
    unsigned int count = 0;
    if constexpr (dim == 2)
    {
      // Sweep over x: sort by the left end, compare with the segments
      // that start before this one ends.
      std::vector<unsigned int> order(faces.size());
      for (unsigned int i = 0; i < order.size(); ++i)
        order[i] = i;
      const auto lo = [&](unsigned int i)
      { return std::min(points[faces[i][0]][0], points[faces[i][1]][0]); };
      const auto hi = [&](unsigned int i)
      { return std::max(points[faces[i][0]][0], points[faces[i][1]][0]); };
      std::sort(order.begin(),
                order.end(),
                [&](unsigned int a, unsigned b) { return lo(a) < lo(b); });
      for (unsigned int a = 0; a < order.size(); ++a)
        for (unsigned int b = a + 1;
             b < order.size() && lo(order[b]) <= hi(order[a]);
             ++b)
        {
          const auto &s = faces[order[a]], &r = faces[order[b]];
          if (s[0] == r[0] || s[0] == r[1] || s[1] == r[0] || s[1] == r[1])
            continue;
          if (segments_meet(
                points[s[0]], points[s[1]], points[r[0]], points[r[1]]))
            ++count;
        }
    }
    else
    {
      std::vector<Point<3>> points_3d;
      for (const auto &p : points)
        points_3d.emplace_back(p[0], p[1], p[dim - 1]);
      std::vector<std::array<unsigned int, 3>> tris;
      for (const auto &f : faces)
        for (const auto &t : split(f))
          tris.push_back(t);
      count = intersecting_triangle_pairs(points_3d, tris).size();
    }
    return count;
  }



  template <int dim>
  void
  DeformedSurface<dim>::write(const std::string &filename,
                              const Fields      &fields) const
  {
    PointData data;
    for (const auto &[name, values] : fields)
      data.scalars.emplace_back(name, &values);
    std::ofstream out(filename);
    out.precision(10);
    std::vector<Point<3>> points_3d;
    for (const auto &p : points)
      points_3d.emplace_back(p[0], p[1], dim == 3 ? p[dim - 1] : 0.);
    if constexpr (dim == 2)
    {
      std::vector<unsigned int> connectivity;
      for (const auto &f : faces)
        connectivity.insert(connectivity.end(), {f[0], f[1]});
      write_vtu(out, points_3d, connectivity, 2, 3, data);
    }
    else
    {
      std::vector<std::array<unsigned int, 3>> triangles;
      for (const auto &f : faces)
        for (const auto &t : split(f))
          triangles.push_back(t);
      write_ply(
        out, points_3d, triangles, "sulcus deformed outer surface", data);
    }
  }



  template <int dim>
  bool
  DeformedSurface<dim>::write_png(const std::string &filename,
                                  const std::string &title) const
  {
    if (dim != 2)
      return false;
    std::ostringstream data;
    data.precision(10);
    for (const auto &f : faces)
      data << points[f[0]][0] << ' ' << points[f[0]][1] << '\n'
           << points[f[1]][0] << ' ' << points[f[1]][1] << "\n\n";
    return run_gnuplot(filename,
                       data.str(),
                       [&](const std::string &file)
                       {
                         return "set terminal png size 900,900\nset output '"
                                + filename
                                + "'\nset size ratio -1\nunset key\nset title '"
                                + title + "'\nplot '" + file
                                + "' with lines lw 2 lc rgb '#8b1a1a'\n";
                       });
  }



  template struct DeformedSurface<2>;
  template struct DeformedSurface<3>;
} // namespace sulcus
