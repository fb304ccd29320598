#include <deal.II/base/geometry_info.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/boundary_ids.h>
#include <sulcus/geometry/cortex_layers.h>
#include <sulcus/geometry/local_width.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/tet_mesh.h>

#include "mesh_import_tools.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <utility>

namespace sulcus
{
  namespace
  {
    using namespace mesh_import_tools;

    std::string
    layer_path(const std::string &entry)
    {
      return path("Cortex layers/" + entry);
    }

    /**
     * A face of one hexahedron only: its vertices in the face's
     * lexicographic order and its outward area vector.
     */
    struct BoundaryQuad
    {
      std::array<unsigned int, 4> v;
      Tensor<1, 3>                area;
      /** Whether (v1 - v0) x (v2 - v0) points out of the body. */
      bool right_handed = true;
    };

    std::vector<BoundaryQuad>
    boundary_quads(const std::vector<CellData<3>> &cells,
                   const std::vector<Point<3>>    &x)
    {
      struct Entry
      {
        std::array<unsigned int, 4> key;
        unsigned int                cell, face;
      };
      std::vector<Entry> all;
      all.reserve(6 * cells.size());
      for (unsigned int c = 0; c < cells.size(); ++c)
        for (const unsigned int f : GeometryInfo<3>::face_indices())
        {
          Entry e{{}, c, f};
          for (unsigned int i = 0; i < 4; ++i)
            e.key[i]
              = cells[c].vertices[GeometryInfo<3>::face_to_cell_vertices(f, i)];
          std::sort(e.key.begin(), e.key.end());
          all.push_back(e);
        }
      std::sort(all.begin(),
                all.end(),
                [](const Entry &a, const Entry &b) { return a.key < b.key; });

      std::vector<BoundaryQuad> quads;
      for (std::size_t i = 0; i < all.size();)
      {
        std::size_t j = i + 1;
        while (j < all.size() && all[j].key == all[i].key)
          ++j;
        if (j == i + 1)
        {
          const auto  &cell = cells[all[i].cell];
          BoundaryQuad q;
          for (unsigned int k = 0; k < 4; ++k)
            q.v[k] = cell.vertices[GeometryInfo<3>::face_to_cell_vertices(
              all[i].face, k)];
          // Lexicographic (0, 1, 2, 3) is the cycle 0, 1, 3, 2.
          const Tensor<1, 3> area
            = 0.5
              * cross_product_3d(x[q.v[3]] - x[q.v[0]], x[q.v[2]] - x[q.v[1]]);
          Point<3> face_centre, cell_centre;
          for (const unsigned int v : q.v)
            face_centre += x[v] / 4.;
          for (const unsigned int v : cell.vertices)
            cell_centre += x[v] / 8.;
          q.right_handed = area * (face_centre - cell_centre) > 0.;
          q.area         = q.right_handed ? area : -area;
          quads.push_back(q);
        }
        i = j;
      }
      return quads;
    }

    /** Adjacency lists in compressed form. */
    struct Graph
    {
      std::vector<unsigned int> start, next;

      std::pair<const unsigned int *, const unsigned int *>
      operator[](const unsigned int v) const
      {
        return {next.data() + start[v], next.data() + start[v + 1]};
      }
    };

    Graph
    make_graph(std::vector<std::pair<unsigned int, unsigned int>> &edges,
               const unsigned int                                  n)
    {
      const std::size_t m = edges.size();
      // Reserved first: emplace_back takes its arguments by reference.
      edges.reserve(2 * m);
      for (std::size_t i = 0; i < m; ++i)
        edges.emplace_back(edges[i].second, edges[i].first);
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      Graph g;
      g.start.assign(n + 1, 0);
      for (const auto &e : edges)
        ++g.start[e.first + 1];
      for (unsigned int v = 0; v < n; ++v)
        g.start[v + 1] += g.start[v];
      g.next.reserve(edges.size());
      for (const auto &e : edges)
        g.next.push_back(e.second);
      return g;
    }

    std::string
    point_text(const Point<3> &p)
    {
      return "(" + format(p[0], 3) + ", " + format(p[1], 3) + ", "
             + format(p[2], 3) + ")";
    }

    /**
     * Barycentric coordinates of @p p (a point of the triangle a, b, c or
     * near it) with respect to its corners, clipped to the triangle.
     */
    std::array<double, 3>
    barycentric(const Point<3> &p,
                const Point<3> &a,
                const Point<3> &b,
                const Point<3> &c)
    {
      const Tensor<1, 3> u = b - a, v = c - a, w = p - a;
      const double       uu = u * u, uv = u * v, vv = v * v;
      const double       det = uu * vv - uv * uv;
      if (!(det > 0.))
        return {{1. / 3., 1. / 3., 1. / 3.}};
      double       beta  = std::max(0., (vv * (w * u) - uv * (w * v)) / det);
      double       gamma = std::max(0., (uu * (w * v) - uv * (w * u)) / det);
      double       alpha = std::max(0., 1. - beta - gamma);
      const double sum   = alpha + beta + gamma;
      return {{alpha / sum, beta / sum, gamma / sum}};
    }

    /**
     * The scaled Jacobian of boundary quadrilateral @p q at positions @p x,
     * with respect to its outward area vector at the positions it was
     * found at: the smallest corner sine, negative where a corner turns
     * the other way.
     */
    double
    quad_scaled_jacobian(const BoundaryQuad &q, const std::vector<Point<3>> &x)
    {
      // Corner k with its two neighbours along the cycle 0, 1, 3, 2; the
      // corner normals a x b of that cycle point along the lexicographic
      // normal.
      static constexpr unsigned int cycle[4] = {0, 1, 3, 2};
      const Tensor<1, 3>            unit
        = (q.right_handed ? 1. : -1.) * q.area / q.area.norm();
      double worst = 1.;
      for (unsigned int k = 0; k < 4; ++k)
      {
        const Point<3>    &corner = x[q.v[cycle[k]]];
        const Tensor<1, 3> a      = x[q.v[cycle[(k + 1) % 4]]] - corner;
        const Tensor<1, 3> b      = x[q.v[cycle[(k + 3) % 4]]] - corner;
        const double       l      = a.norm() * b.norm();
        worst
          = std::min(worst, l > 0. ? cross_product_3d(a, b) * unit / l : -1.);
      }
      return worst;
    }

    /**
     * Move the surface vertices of quadrilaterals with a folded or nearly
     * folded corner (scaled Jacobian below 0.2 against their own normal)
     * towards the mean of their surface neighbours, projected back on the
     * input surface, wherever that raises the worst corner of the quads
     * and cells around them; 10 passes. A layer cell copies its outer
     * face's corners, so a fold there would invert it whatever the depth.
     * (The tetrahedra's boundary triangles, split and fitted to the
     * surface, fold where a gap of the surface is narrower than the cells,
     * as the interhemispheric fissure near the poles.) Returns the number
     * of moves.
     */
    template <typename Pinned>
    unsigned int
    unfold_surface_quads(std::vector<Point<3>>           &x,
                         const std::vector<CellData<3>>  &cells,
                         const std::vector<BoundaryQuad> &quads,
                         const SurfaceDistance<3>        &surface,
                         const Pinned                    &pinned)
    {
      const double                           threshold = 0.2;
      std::vector<std::vector<unsigned int>> quads_at(x.size()),
        neighbours(x.size());
      for (unsigned int i = 0; i < quads.size(); ++i)
      {
        static constexpr unsigned int cycle[4] = {0, 1, 3, 2};
        for (unsigned int k = 0; k < 4; ++k)
        {
          quads_at[quads[i].v[k]].push_back(i);
          neighbours[quads[i].v[cycle[k]]].push_back(
            quads[i].v[cycle[(k + 1) % 4]]);
          neighbours[quads[i].v[cycle[(k + 1) % 4]]].push_back(
            quads[i].v[cycle[k]]);
        }
      }
      const auto around  = cells_at_vertices(cells, x.size());
      const auto quad_sj = [&](const unsigned int i)
      { return quad_scaled_jacobian(quads[i], x); };
      const auto worst_at = [&](const unsigned int v)
      {
        double worst = worst_scaled_jacobian(around[v], cells, x);
        for (const unsigned int i : quads_at[v])
          worst = std::min(worst, quad_sj(i));
        return worst;
      };

      unsigned int n_moves = 0;
      for (unsigned int pass = 0; pass < 10; ++pass)
      {
        std::vector<char> candidate(x.size(), 0);
        for (unsigned int i = 0; i < quads.size(); ++i)
          if (quad_sj(i) < threshold)
            for (const unsigned int v : quads[i].v)
              candidate[v] = 1;
        bool any = false;
        for (unsigned int v = 0; v < x.size(); ++v)
          if (candidate[v] && !pinned(v) && !neighbours[v].empty())
          {
            // Pattern search on the surface: the mean of the neighbours
            // and steps along two tangents, projected on the side the
            // vertex faces (in a narrow gap the other wall may be nearer).
            Point<3>     mean;
            double       edge = 0.;
            Tensor<1, 3> facing;
            for (const unsigned int w : neighbours[v])
            {
              mean += x[w] / double(neighbours[v].size());
              edge += x[v].distance(x[w]) / double(neighbours[v].size());
            }
            for (const unsigned int i : quads_at[v])
              facing += quads[i].area;
            facing /= facing.norm();
            Tensor<1, 3> t1 = cross_product_3d(facing,
                                               std::abs(facing[0]) < 0.9
                                                 ? Tensor<1, 3>({1., 0., 0.})
                                                 : Tensor<1, 3>({0., 1., 0.}));
            t1 /= t1.norm();
            const Tensor<1, 3>    t2 = cross_product_3d(facing, t1);
            std::vector<Point<3>> trials{mean};
            for (double h = 0.5 * edge; h > 0.05 * edge; h /= 2.)
              for (const Tensor<1, 3> &t : {t1, -t1, t2, -t2})
                trials.push_back(x[v] + h * t);
            const Point<3> old    = x[v];
            double         best   = worst_at(v);
            Point<3>       chosen = old;
            for (const Point<3> &trial : trials)
            {
              x[v]             = surface.closest_point(trial, facing);
              const double now = worst_at(v);
              if (now > best)
              {
                best   = now;
                chosen = x[v];
              }
            }
            x[v] = chosen;
            if (chosen.distance(old) > 0.)
            {
              ++n_moves;
              any = true;
            }
          }
        if (!any)
          break;
      }
      return n_moves;
    }

    /**
     * The volume of a trilinear hexahedron (lexicographic corners): the
     * integral of its Jacobian determinant, a polynomial of degree two in
     * each reference coordinate, which the 2 x 2 x 2 Gauss rule integrates
     * exactly.
     */
    double
    hexahedron_volume(const std::array<Point<3>, 8> &x)
    {
      const double g      = 0.5 / std::sqrt(3.);
      double       volume = 0.;
      for (const double a : {0.5 - g, 0.5 + g})
        for (const double b : {0.5 - g, 0.5 + g})
          for (const double c : {0.5 - g, 0.5 + g})
          {
            const std::array<double, 3> xi{{a, b, c}};
            Tensor<2, 3>                jacobian;
            for (unsigned int v = 0; v < 8; ++v)
              for (unsigned int d = 0; d < 3; ++d)
              {
                // d/dxi_d of the product of (xi_e or 1 - xi_e).
                double derivative = 1.;
                for (unsigned int e = 0; e < 3; ++e)
                {
                  const bool upper = (v >> e) & 1;
                  derivative *= e == d ? (upper ? 1. : -1.)
                                       : (upper ? xi[e] : 1. - xi[e]);
                }
                for (unsigned int i = 0; i < 3; ++i)
                  jacobian[i][d] += x[v][i] * derivative;
              }
            volume += determinant(jacobian) / 8.;
          }
      return volume;
    }

    double
    median(std::vector<double> values)
    {
      if (values.empty())
        return 0.;
      const auto middle = values.begin() + values.size() / 2;
      std::nth_element(values.begin(), middle, values.end());
      return *middle;
    }
  } // namespace



  std::vector<double>
  CortexLayerParameters::interface_depths() const
  {
    std::vector<double> z(n_layers + 1, 0.);
    double              thickness = 1.;
    for (unsigned int k = 0; k < n_layers; ++k, thickness *= grading)
      z[k + 1] = z[k] + thickness;
    for (auto &d : z)
      d *= depth / z.back();
    return z;
  }



  std::vector<std::string>
  CortexLayerReport::lines(const CortexLayerParameters &prm) const
  {
    const auto               z = prm.interface_depths();
    std::vector<std::string> out;
    out.push_back("cortex layers: " + std::to_string(prm.n_layers)
                  + " layers of " + format(z[1], 3) + " (outermost) to "
                  + format(z.back() - z[z.size() - 2], 3)
                  + " (innermost), depth " + format(prm.depth, 3)
                  + " asked, inradius " + format(inradius, 3));
    std::string achieved
      = "cortex layers: depth achieved min " + format(smallest_fraction, 3)
        + ", median " + format(median_fraction, 3)
        + " of the asked; reduced at " + std::to_string(n_reduced) + " of "
        + std::to_string(n_surface_vertices) + " surface vertices";
    if (n_reduced > 0)
    {
      std::ostringstream where;
      where << smallest_at;
      achieved += " (least at " + where.str() + ", " + std::to_string(rounds)
                  + " rounds against sheared cells)";
    }
    out.push_back(achieved);
    out.push_back(
      "cortex layers: " + std::to_string(n_layer_cells)
      + " layer hexahedra (material id 1) on " + std::to_string(n_inner_cells)
      + " inner ones; outermost layer width/thickness " + format(min_aspect, 3)
      + " to " + format(max_aspect, 3) + " (median " + format(median_aspect, 3)
      + "); smallest scaled Jacobian " + format(worst_layer_jacobian)
      + " (layers), " + format(worst_inner_jacobian) + " (inside)");
    out.push_back("cortex layers: volume of the layers "
                  + format(layer_volume, 6));
    return out;
  }



  namespace
  {
    /**
     * Why no layer fits at @p at: the narrowest slot or thin part of the
     * input surface within two cells of it (local_width() at the surface
     * vertices projected onto it), if that is narrower than the cells (the
     * longest edge of the surface quads there); else the surface is too
     * sharp there for its cells (a corner) or their mesh folded.
     */
    std::string
    narrowest_near(const std::vector<Point<3>>     &vertices,
                   const std::vector<BoundaryQuad> &quads,
                   const SurfaceDistance<3>        &surface,
                   const Point<3>                  &at)
    {
      static constexpr unsigned int cycle[4] = {0, 1, 3, 2};
      const auto edge = [&](const BoundaryQuad &q, const unsigned int k) {
        return vertices[q.v[cycle[k]]].distance(
          vertices[q.v[cycle[(k + 1) % 4]]]);
      };
      double size = 0.;
      for (const auto &q : quads)
        for (unsigned int k = 0; k < 4; ++k)
          if (vertices[q.v[cycle[k]]].distance(at) < 2. * edge(q, k))
            size = std::max(size, edge(q, k));
      double   narrowest = size;
      Point<3> where;
      for (const auto &q : quads)
        for (const unsigned int v : q.v)
          if (vertices[v].distance(at) < 2. * size)
          {
            const Point<3> x = surface.closest_point(vertices[v]);
            const double   width
              = local_width(surface, x, surface.normal_near(x));
            if (width < narrowest)
            {
              narrowest = width;
              where     = x;
            }
          }
      if (!(narrowest < size))
        return "no slot or thin part of the surface nearby is narrower "
               "than its cells of "
               + format(size, 3)
               + ": the surface is sharper there than its cells can follow, "
                 "or their mesh folded";
      return "the surface there is about " + format(narrowest, 2)
             + " across a slot or thin part (near " + point_text(where)
             + "), narrower than its cells of " + format(size, 3)
             + ", so that the cells across it fold onto each other";
    }
  } // namespace



  CortexLayerReport
  insert_cortex_layers(std::vector<Point<3>>           &vertices,
                       std::vector<CellData<3>>        &cells,
                       const SurfaceDistance<3>        &surface,
                       const CortexLayerParameters     &prm,
                       const std::optional<LayerPlane> &plane)
  {
    CortexLayerReport  report;
    const unsigned int n_vertices = vertices.size();
    const double       tolerance  = 1e-9;
    const auto         on_plane   = [&](const unsigned int v)
    {
      return plane
             && std::abs(vertices[v][plane->axis] - plane->position)
                  < tolerance;
    };

    // The extruded quadrilaterals: the boundary but for the cut face,
    // unfolded first where the surface mesh has folded corners.
    std::vector<char> at_boundary(n_vertices, 0);
    const auto        extruded_quads = [&]()
    {
      std::vector<BoundaryQuad> all;
      for (const auto &q : boundary_quads(cells, vertices))
      {
        for (const unsigned int v : q.v)
          at_boundary[v] = 1;
        if (!(on_plane(q.v[0]) && on_plane(q.v[1]) && on_plane(q.v[2])
              && on_plane(q.v[3])))
          all.push_back(q);
      }
      return all;
    };
    std::vector<BoundaryQuad> quads = extruded_quads();
    report.n_unfolded
      = unfold_surface_quads(vertices, cells, quads, surface, on_plane);
    if (report.n_unfolded > 0)
      quads = extruded_quads();

    std::vector<char> is_surface(n_vertices, 0);
    for (const auto &q : quads)
      for (const unsigned int v : q.v)
        is_surface[v] = 1;

    for (unsigned int v = 0; v < n_vertices; ++v)
      if (!at_boundary[v])
        report.inradius
          = std::max(report.inradius, surface.distance(vertices[v]));
    if (prm.depth > 0.5 * report.inradius)
      throw InputError(layer_path("Depth"),
                       "the cortex layers need room inside the body: the "
                       "depth "
                         + format(prm.depth, 4)
                         + " is more than half the inradius of the body ("
                         + format(report.inradius, 4)
                         + ", the largest distance of a mesh vertex from the "
                           "surface)");

    // Smoothed outward normals of the surface vertices.
    std::vector<std::pair<unsigned int, unsigned int>> surface_edges;
    std::vector<Tensor<1, 3>>                          normal(n_vertices);
    for (const auto &q : quads)
    {
      static constexpr unsigned int cycle[4] = {0, 1, 3, 2};
      for (unsigned int k = 0; k < 4; ++k)
      {
        normal[q.v[k]] += q.area;
        surface_edges.emplace_back(q.v[cycle[k]], q.v[cycle[(k + 1) % 4]]);
      }
    }
    const Graph surface_graph = make_graph(surface_edges, n_vertices);
    const auto  normalise     = [&](std::vector<Tensor<1, 3>> &n)
    {
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (is_surface[v])
        {
          if (on_plane(v))
            n[v][plane->axis] = 0.;
          if (n[v].norm() > 0.)
            n[v] /= n[v].norm();
        }
    };
    normalise(normal);
    // Where the smoothed normals twist a layer cell (the end of a slit,
    // where the quads are barely unfolded), a vertex takes instead the
    // direction that sees all its quad corners best: the mean of the unit
    // corner normals, pulled towards the worst seen corner until every
    // corner sees it at a sine of at least 0.2 (or 20 tries).
    std::vector<std::vector<Tensor<1, 3>>> corner_normals(n_vertices);
    for (const auto &q : quads)
    {
      static constexpr unsigned int cycle[4] = {0, 1, 3, 2};
      for (unsigned int k = 0; k < 4; ++k)
      {
        const unsigned int v = q.v[cycle[k]];
        Tensor<1, 3>       c
          = cross_product_3d(vertices[q.v[cycle[(k + 1) % 4]]] - vertices[v],
                             vertices[q.v[cycle[(k + 3) % 4]]] - vertices[v]);
        if (c * q.area < 0.)
          c = -c;
        if (c.norm() > 0.)
          corner_normals[v].push_back(c / c.norm());
      }
    }
    const auto visible_normal = [&](const unsigned int v)
    {
      Tensor<1, 3> n;
      for (const auto &c : corner_normals[v])
        n += c;
      for (unsigned int attempt = 0; attempt < 20 && n.norm() > 0.; ++attempt)
      {
        n /= n.norm();
        const auto worst
          = std::min_element(corner_normals[v].begin(),
                             corner_normals[v].end(),
                             [&](const Tensor<1, 3> &a, const Tensor<1, 3> &b)
                             { return a * n < b * n; });
        if (*worst * n >= 0.2)
          break;
        n += 0.5 * *worst;
      }
      if (on_plane(v))
        n[plane->axis] = 0.;
      return n.norm() > 0. ? n / n.norm() : normal[v];
    };
    for (unsigned int pass = 0; pass < 3; ++pass)
    {
      std::vector<Tensor<1, 3>> smoothed = normal;
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (is_surface[v])
          for (auto [w, end] = surface_graph[v]; w != end; ++w)
            smoothed[v] += normal[*w];
      normal = std::move(smoothed);
      normalise(normal);
    }

    // Room under every surface vertex: how deep a probe along the inward
    // normal stays clear of the rest of the surface (0.8 of its depth
    // from it), in steps of a quarter of the depth up to four depths. The
    // layers take at most half of it, and the move of the inner mesh fades
    // out within it, so that the two sides of a thin gyrus never meet.
    const double        step = prm.depth / 4.;
    std::vector<double> depth(n_vertices, 0.), reach(n_vertices, 0.);
    for (unsigned int v = 0; v < n_vertices; ++v)
      if (is_surface[v])
      {
        for (unsigned int k = 1; k <= 16; ++k)
        {
          const double t = k * step;
          if (surface.distance(vertices[v] - t * normal[v]) < 0.8 * t)
            break;
          reach[v] = t;
        }
        reach[v] = std::max(reach[v], step);
        depth[v] = std::min(prm.depth, 0.5 * reach[v]);
      }
    // f_v <= f_w + slope |x_v - x_w|: shortest paths from every vertex.
    const auto limit_slope = [&](std::vector<double> &f, const double slope)
    {
      using Item = std::pair<double, unsigned int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (is_surface[v])
          queue.emplace(f[v], v);
      while (!queue.empty())
      {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > f[v])
          continue;
        for (auto [w, end] = surface_graph[v]; w != end; ++w)
        {
          const double bound = d + slope * vertices[v].distance(vertices[*w]);
          if (bound < f[*w])
          {
            f[*w] = bound;
            queue.emplace(bound, *w);
          }
        }
      }
    };
    limit_slope(reach, 0.5);
    for (unsigned int v = 0; v < n_vertices; ++v)
      depth[v] = std::min(depth[v], 0.5 * reach[v]);

    // The extruded surface as triangles, to carry the surface fields to
    // the inner vertices near it.
    std::vector<std::array<unsigned int, 3>> triangles;
    SurfaceDistance<3>                       layer_surface;
    {
      std::vector<std::array<Point<3>, 3>> simplices;
      for (const auto &q : quads)
      {
        // The cycle 0, 1, 3, 2 split along 0-3; reversed for a quad whose
        // lexicographic normal points inwards.
        const std::array<std::array<unsigned int, 3>, 2> halves
          = q.right_handed
              ? std::array<std::array<unsigned int, 3>, 2>{{{{0, 1, 3}},
                                                            {{0, 3, 2}}}}
              : std::array<std::array<unsigned int, 3>, 2>{
                {{{0, 3, 1}}, {{0, 2, 3}}}};
        for (const auto &h : halves)
        {
          triangles.push_back({{q.v[h[0]], q.v[h[1]], q.v[h[2]]}});
          simplices.push_back(
            {{vertices[q.v[h[0]]], vertices[q.v[h[1]]], vertices[q.v[h[2]]]}});
        }
      }
      layer_surface.reinit(simplices);
    }

    const auto cell_jacobian
      = [&](const CellData<3> &c, const std::vector<Point<3>> &x)
    {
      std::array<Point<3>, 8> corners;
      for (unsigned int k = 0; k < 8; ++k)
        corners[k] = x[c.vertices[k]];
      return scaled_jacobian<3>(corners);
    };
    // A cell counts as sheared if the shrink halved its scaled Jacobian and
    // left it below the worst the mesh had (at least 0.05).
    std::vector<double> jacobian_before(cells.size());
    for (unsigned int c = 0; c < cells.size(); ++c)
      jacobian_before[c] = cell_jacobian(cells[c], vertices);
    const double acceptable = std::max(
      0.05, *std::min_element(jacobian_before.begin(), jacobian_before.end()));
    std::vector<double> quad_before(quads.size());
    for (unsigned int i = 0; i < quads.size(); ++i)
      quad_before[i] = quad_scaled_jacobian(quads[i], vertices);

    // Every inner vertex within reach of the surface: the surface vertices
    // of its closest triangle, the barycentric weights of the closest
    // point, and the fade 1 - 3 r^2 + 2 r^3 of its distance r over the
    // reach there (flat at the surface, so the cells next to it move
    // rigidly, and compressing at most by 1.5 depth / reach further in).
    struct Shadow
    {
      std::array<unsigned int, 3> of{};
      std::array<double, 3>       lambda{};
      double                      weight = 0.;
    };
    std::vector<Shadow> shadow(n_vertices);
    for (unsigned int v = 0; v < n_vertices; ++v)
      if (!is_surface[v])
      {
        Point<3>          p;
        const std::size_t t   = layer_surface.nearest_simplex(vertices[v], p);
        const auto       &tri = triangles[t];
        Shadow           &c   = shadow[v];
        c.of                  = tri;
        c.lambda              = barycentric(p,
                               vertices[tri[0]],
                               vertices[tri[1]],
                               vertices[tri[2]]);
        double l              = 0.;
        for (unsigned int i = 0; i < 3; ++i)
          l += c.lambda[i] * reach[tri[i]];
        const double r = vertices[v].distance(p) / l;
        c.weight       = r < 1. ? 1. - r * r * (3. - 2. * r) : 0.;
      }

    const std::vector<double> z = prm.interface_depths();
    std::vector<Point<3>>     moved;
    const unsigned int        max_rounds = 12;
    for (report.rounds = 0;; ++report.rounds)
    {
      limit_slope(depth, 0.1);
      // Shrink: the surface vertices inwards by their depth, the inner ones
      // near the surface with the surface fields at their closest point,
      // faded out smoothly with depth (see the class documentation).
      std::vector<Tensor<1, 3>> move(n_vertices);
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (is_surface[v])
          move[v] = -depth[v] * normal[v];
        else
        {
          const Shadow &c = shadow[v];
          if (c.weight > 0.)
          {
            Tensor<1, 3> n;
            double       d = 0.;
            for (unsigned int i = 0; i < 3; ++i)
            {
              n += c.lambda[i] * normal[c.of[i]];
              d += c.lambda[i] * depth[c.of[i]];
            }
            move[v] = -(d * c.weight / n.norm()) * n;
            if (on_plane(v))
              move[v][plane->axis] = 0.;
          }
        }
      moved = vertices;
      for (unsigned int v = 0; v < n_vertices; ++v)
        moved[v] += move[v];
      smooth_hexahedra(moved, cells, 10);

      // Cells the shrink sheared, and layer cells whose inner face turned
      // against the outer one.
      std::vector<char> bad(n_vertices, 0);
      bool              any = false, inverted = false;
      Point<3>          inverted_at;
      const auto        note_inverted = [&](const auto &indices)
      {
        if (inverted)
          return;
        inverted = true;
        for (const unsigned int v : indices)
          inverted_at += vertices[v] / double(indices.size());
      };
      for (unsigned int c = 0; c < cells.size(); ++c)
      {
        const double j = cell_jacobian(cells[c], moved);
        if (j < std::min(0.5 * jacobian_before[c], acceptable))
        {
          any = true;
          if (!(j > 0.))
            note_inverted(cells[c].vertices);
          for (const unsigned int v : cells[c].vertices)
            bad[v] = 1;
        }
      }
      for (unsigned int i = 0; i < quads.size(); ++i)
      {
        const double j = quad_scaled_jacobian(quads[i], moved);
        // A quad that came folded from the surface mesh counts only if the
        // shrink made it much worse.
        const double before = quad_before[i];
        if (before > 0. ? j < std::min(0.5 * before, acceptable)
                        : j < before - 0.25)
        {
          any = true;
          if (!(j > 0.) && before > 0.)
            note_inverted(quads[i].v);
          for (const unsigned int v : quads[i].v)
            bad[v] = 1;
        }
      }
      // Layer cells twisted by normals that turn faster than the quad
      // (at the end of a slit): those vertices take the normal that sees
      // their quad corners best, and a smaller depth.
      std::vector<char> twisted(n_vertices, 0);
      for (const auto &q : quads)
      {
        std::array<unsigned int, 4> v = q.v;
        if (!q.right_handed)
          std::swap(v[1], v[2]);
        std::array<Point<3>, 8> corners;
        for (unsigned int i = 0; i < 4; ++i)
        {
          corners[i]     = moved[v[i]];
          corners[i + 4] = vertices[v[i]];
        }
        const double j = scaled_jacobian<3>(corners);
        if (j < acceptable)
        {
          any = true;
          if (!(j > 0.))
            note_inverted(q.v);
          for (const unsigned int w : q.v)
            twisted[w] = 1;
        }
      }
      if (!any)
        break;
      if (report.rounds == max_rounds)
      {
        if (!inverted)
          break;
        throw InputError(
          layer_path("Depth"),
          "shrinking the mesh for cortex layers of depth "
            + format(prm.depth, 4) + " leaves an inverted cell near "
            + point_text(inverted_at) + " after " + std::to_string(max_rounds)
            + " rounds of reduced depth: "
            + narrowest_near(vertices, quads, surface, inverted_at)
            + "; ask for a smaller surface cell size there "
              "or smooth the surface (Surface smoothing)");
      }
      // The surface vertices that moved the sheared cells: their own, and
      // those of their inner vertices' closest triangles, and two edges
      // around them on the surface.
      std::vector<char> source(n_vertices, 0);
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (bad[v] || twisted[v])
        {
          if (is_surface[v])
            source[v] = 1;
          else if (shadow[v].weight > 0.)
            for (const unsigned int w : shadow[v].of)
              source[w] = 1;
        }
      for (unsigned int widen = 0; widen < 2; ++widen)
      {
        std::vector<char> wider = source;
        for (unsigned int v = 0; v < n_vertices; ++v)
          if (source[v])
            for (auto [w, end] = surface_graph[v]; w != end; ++w)
              wider[*w] = 1;
        source = std::move(wider);
      }
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (source[v])
          depth[v] *= 0.7;
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (twisted[v])
          normal[v] = visible_normal(v);
    }

    // The inner mesh: smoothed once more with its new boundary fixed.
    std::vector<Point<3>> outer = vertices;
    vertices                    = std::move(moved);
    report.worst_inner_jacobian = smooth_hexahedra(vertices, cells, 5);
    report.n_inner_cells        = cells.size();
    for (auto &c : cells)
      c.material_id = MaterialId::interior;

    // The layers: level 0 is the surface, level N the inner mesh's
    // boundary (the original vertex numbers).
    const unsigned int        n = prm.n_layers;
    std::vector<unsigned int> first_new(n_vertices,
                                        numbers::invalid_unsigned_int);
    std::vector<double>       fractions;
    for (unsigned int v = 0; v < n_vertices; ++v)
      if (is_surface[v])
      {
        first_new[v] = vertices.size();
        for (unsigned int k = 0; k < n; ++k)
          vertices.push_back(outer[v]
                             + (z[k] / prm.depth) * (vertices[v] - outer[v]));
        const double f = depth[v] / prm.depth;
        fractions.push_back(f);
        ++report.n_surface_vertices;
        if (f < 1. - 1e-12)
          ++report.n_reduced;
        if (f < report.smallest_fraction)
        {
          report.smallest_fraction = f;
          report.smallest_at       = outer[v];
        }
      }
    report.median_fraction = median(fractions);
    const auto level       = [&](const unsigned int v, const unsigned int k)
    { return k == n ? v : first_new[v] + k; };

    std::vector<double> aspects;
    report.worst_layer_jacobian = 1.;
    for (const auto &q : quads)
    {
      std::array<unsigned int, 4> v = q.v;
      if (!q.right_handed)
        std::swap(v[1], v[2]);
      for (unsigned int k = 0; k < n; ++k)
      {
        CellData<3> c;
        for (unsigned int i = 0; i < 4; ++i)
        {
          c.vertices[i]     = level(v[i], k + 1);
          c.vertices[i + 4] = level(v[i], k);
        }
        c.material_id = MaterialId::cortex_layers;
        report.worst_layer_jacobian
          = std::min(report.worst_layer_jacobian, cell_jacobian(c, vertices));
        std::array<Point<3>, 8> corners;
        for (unsigned int i = 0; i < 8; ++i)
          corners[i] = vertices[c.vertices[i]];
        report.layer_volume += hexahedron_volume(corners);
        cells.push_back(c);
      }
      double thickness = 0.;
      for (const unsigned int i : v)
        thickness += depth[i] * z[1] / prm.depth / 4.;
      aspects.push_back(std::sqrt(q.area.norm()) / thickness);
    }
    report.n_layer_cells = cells.size() - report.n_inner_cells;
    if (!aspects.empty())
    {
      report.min_aspect    = *std::min_element(aspects.begin(), aspects.end());
      report.max_aspect    = *std::max_element(aspects.begin(), aspects.end());
      report.median_aspect = median(aspects);
    }
    if (!(report.worst_layer_jacobian > 0.))
      throw InputError(layer_path("Depth"),
                       "a layer cell of the cortex layers of depth "
                         + format(prm.depth, 4)
                         + " is inverted: ask for a smaller depth or more "
                           "surface cells");
    return report;
  }
} // namespace sulcus
