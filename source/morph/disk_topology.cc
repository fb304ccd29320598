#include <sulcus/base/disjoint_sets.h>
#include <sulcus/base/input_error.h>
#include <sulcus/morph/disk_topology.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <unordered_map>

namespace sulcus
{
  namespace
  {
    SurfaceMesh
    to_surface(const TriangleMesh &mesh)
    {
      return {mesh.vertices(), mesh.triangles()};
    }

    /**
     * The point where the segment p-q crosses the plane x_axis = position
     * (p and q on opposite sides).
     */
    dealii::Point<3>
    plane_crossing(const dealii::Point<3> &p,
                   const dealii::Point<3> &q,
                   const unsigned int      axis,
                   const double            position)
    {
      const double sp = p[axis] - position, sq = q[axis] - position;
      return p + sp / (sp - sq) * (q - p);
    }

    double
    loop_length(const TriangleMesh &mesh, const std::vector<unsigned int> &l)
    {
      double s = 0;
      for (std::size_t i = 0; i < l.size(); ++i)
        s += mesh.vertex(l[i]).distance(mesh.vertex(l[(i + 1) % l.size()]));
      return s;
    }

    /** Adds a fan about the centroid of @p loop, closing that hole. */
    void
    fill_loop(SurfaceMesh &surface, const std::vector<unsigned int> &loop)
    {
      dealii::Point<3> centre;
      for (const unsigned int v : loop)
        centre += surface.vertices[v];
      centre /= loop.size();
      const unsigned int c = surface.vertices.size();
      surface.vertices.push_back(centre);
      // The boundary runs a -> b in its face; the fill runs b -> a.
      for (std::size_t i = 0; i < loop.size(); ++i)
        surface.triangles.push_back(
          {{loop[(i + 1) % loop.size()], loop[i], c}});
    }

    /**
     * A short non-separating cycle of @p mesh (a handle), as vertices. The
     * mesh is closed for the search by a cap over @p main_loop whose edges
     * are made too long to be used. For each root, the shortest-path tree
     * T and a maximum spanning tree of the dual of the edges not in T (by
     * the length of the cycle each edge closes) leave 2g edges whose cycles
     * through T are non-separating; the shortest over the roots is taken.
     */
    std::vector<unsigned int>
    shortest_handle_cycle(const TriangleMesh              &mesh,
                          const std::vector<unsigned int> &main_loop)
    {
      const unsigned int                       nv    = mesh.n_vertices() + 1;
      const unsigned int                       cap   = nv - 1;
      std::vector<std::array<unsigned int, 3>> faces = mesh.triangles();
      for (std::size_t i = 0; i < main_loop.size(); ++i)
        faces.push_back(
          {{main_loop[(i + 1) % main_loop.size()], main_loop[i], cap}});

      // Edges with their two faces.
      struct Edge
      {
        unsigned int a, b;
        unsigned int face[2];
        double       length;
      };
      std::vector<Edge>                                               edges;
      std::unordered_map<unsigned long long, unsigned int>            index;
      std::vector<std::vector<std::pair<unsigned int, unsigned int>>> adj(nv);
      double                                                          total = 0;
      for (unsigned int f = 0; f < faces.size(); ++f)
        for (unsigned int k = 0; k < 3; ++k)
        {
          const unsigned int a = std::min(faces[f][k], faces[f][(k + 1) % 3]);
          const unsigned int b = std::max(faces[f][k], faces[f][(k + 1) % 3]);
          const unsigned long long key = (unsigned long long)(a)*nv + b;
          const auto               it  = index.find(key);
          if (it != index.end())
          {
            edges[it->second].face[1] = f;
            continue;
          }
          const double length
            = (b == cap) ? 0. : mesh.vertex(a).distance(mesh.vertex(b));
          total += length;
          index[key] = edges.size();
          adj[a].emplace_back(b, edges.size());
          adj[b].emplace_back(a, edges.size());
          edges.push_back({a, b, {f, f}, length});
        }
      for (auto &e : edges)
        if (e.b == cap)
          e.length = 10 * total + 1; // never worth it

      std::vector<unsigned int> best;
      double       best_length = std::numeric_limits<double>::max();
      std::mt19937 random(12345);
      for (unsigned int trial = 0; trial < 6; ++trial)
      {
        const unsigned int        root = random() % (nv - 1);
        std::vector<double>       dist(nv, std::numeric_limits<double>::max());
        std::vector<unsigned int> parent(nv,
                                         dealii::numbers::invalid_unsigned_int),
          parent_edge(nv, dealii::numbers::invalid_unsigned_int);
        using Item = std::pair<double, unsigned int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        dist[root] = 0;
        queue.emplace(0., root);
        while (!queue.empty())
        {
          const auto [d, v] = queue.top();
          queue.pop();
          if (d > dist[v])
            continue;
          for (const auto &[w, e] : adj[v])
            if (d + edges[e].length < dist[w])
            {
              dist[w]        = d + edges[e].length;
              parent[w]      = v;
              parent_edge[w] = e;
              queue.emplace(dist[w], w);
            }
        }
        std::vector<char> in_tree(edges.size(), 0);
        for (unsigned int v = 0; v < nv; ++v)
          if (parent_edge[v] != dealii::numbers::invalid_unsigned_int)
            in_tree[parent_edge[v]] = 1;
        std::vector<unsigned int> order;
        for (unsigned int e = 0; e < edges.size(); ++e)
          if (!in_tree[e])
            order.push_back(e);
        const auto sigma = [&](const unsigned int e)
        { return dist[edges[e].a] + dist[edges[e].b] + edges[e].length; };
        std::sort(order.begin(),
                  order.end(),
                  [&](unsigned int x, unsigned int y)
                  { return sigma(x) > sigma(y); });
        DisjointSets sets(faces.size());
        for (const unsigned int e : order)
        {
          if (sets.join(edges[e].face[0], edges[e].face[1]))
            continue; // a dual tree edge
          if (sigma(e) >= best_length)
            continue;
          // A leftover edge: its cycle through the tree, trimmed at the
          // lowest common ancestor.
          std::vector<unsigned int> up_a, up_b;
          for (unsigned int v = edges[e].a;
               v != dealii::numbers::invalid_unsigned_int;
               v = parent[v])
            up_a.push_back(v);
          for (unsigned int v = edges[e].b;
               v != dealii::numbers::invalid_unsigned_int;
               v = parent[v])
            up_b.push_back(v);
          while (up_a.size() > 1 && up_b.size() > 1
                 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2])
          {
            up_a.pop_back();
            up_b.pop_back();
          }
          up_b.pop_back(); // the common ancestor is at the end of up_a
          std::vector<unsigned int> cycle(up_a.begin(), up_a.end());
          cycle.insert(cycle.end(), up_b.rbegin(), up_b.rend());
          if (std::find(cycle.begin(), cycle.end(), cap) != cycle.end())
            continue;
          best        = cycle;
          best_length = sigma(e);
        }
      }
      return best;
    }

    double
    section_length(const TriangleMesh &mesh,
                   const unsigned int  axis,
                   const double        position)
    {
      double length = 0;
      for (const auto &t : mesh.triangles())
      {
        std::vector<dealii::Point<3>> crossing;
        for (unsigned int k = 0; k < 3; ++k)
        {
          const auto &p = mesh.vertex(t[k]), &q = mesh.vertex(t[(k + 1) % 3]);
          if ((p[axis] < position) != (q[axis] < position))
            crossing.push_back(plane_crossing(p, q, axis, position));
        }
        if (crossing.size() == 2)
          length += crossing[0].distance(crossing[1]);
      }
      return length;
    }
  } // namespace



  std::vector<std::string>
  DiskRepairReport::notes() const
  {
    std::vector<std::string> n;
    if (boundary_loops_before != 1 || genus_before != 0)
      n.push_back("input: genus " + std::to_string(genus_before) + ", "
                  + std::to_string(boundary_loops_before) + " boundary loops");
    if (holes_filled > 0)
      n.push_back(std::to_string(holes_filled)
                  + " holes filled (all boundary loops but the longest)");
    if (handles_cut > 0)
      n.push_back(std::to_string(handles_cut) + " handles cut ("
                  + std::to_string(faces_removed_at_handles)
                  + " faces removed around their shortest cycles)");
    return n;
  }



  std::vector<std::vector<unsigned int>>
  ordered_boundary_loops(const TriangleMesh &mesh)
  {
    // Pinched vertices are split by TriangleMesh, so each boundary vertex
    // starts exactly one boundary edge.
    std::unordered_map<unsigned int, unsigned int> next;
    for (const auto &[a, b] : mesh.boundary_edges())
      next[a] = b;
    std::vector<std::vector<unsigned int>> loops;
    std::vector<char>                      used(mesh.n_vertices(), 0);
    for (unsigned int start = 0; start < mesh.n_vertices(); ++start)
    {
      if (used[start] || !next.count(start))
        continue;
      std::vector<unsigned int> loop;
      for (unsigned int v = start; !used[v] && next.count(v); v = next[v])
      {
        used[v] = 1;
        loop.push_back(v);
      }
      if (loop.size() >= 3)
        loops.push_back(loop);
    }
    std::sort(loops.begin(),
              loops.end(),
              [&](const auto &a, const auto &b)
              { return loop_length(mesh, a) > loop_length(mesh, b); });
    return loops;
  }



  SurfaceMesh
  make_disk(const TriangleMesh &input,
            DiskRepairReport   &report,
            const unsigned int  max_handles)
  {
    report.genus_before          = input.genus();
    report.boundary_loops_before = input.n_boundary_loops();
    if (input.n_boundary_loops() == 0)
      throw InputError(input.source(),
                       0,
                       "the surface is closed, so it cannot be made a disk "
                       "without a cut; cut it first (sulcus-morph "
                       "hemisphere)");
    TriangleMesh::Options keep_largest;
    keep_largest.repair_non_manifold = true;
    keep_largest.keep_largest_only   = true;
    SurfaceMesh current              = to_surface(input);
    for (;;)
    {
      const TriangleMesh mesh(current, input.source(), keep_largest);
      const auto         loops = ordered_boundary_loops(mesh);
      if (loops.empty())
        throw InputError(input.source(),
                         0,
                         "no boundary loop is left after the repair; the "
                         "surface cannot be made a disk");
      current = to_surface(mesh);
      if (loops.size() > 1)
      {
        for (std::size_t i = 1; i < loops.size(); ++i)
          fill_loop(current, loops[i]);
        report.holes_filled += loops.size() - 1;
        continue;
      }
      if (mesh.genus() == 0)
        return current;
      const auto cycle = shortest_handle_cycle(mesh, loops[0]);
      if (report.handles_cut == max_handles || cycle.empty())
        throw InputError(input.source(),
                         0,
                         "could not make the surface a disk: genus "
                           + std::to_string(mesh.genus()) + " is left after "
                           + std::to_string(report.handles_cut)
                           + " handle cuts");
      std::vector<char> on_cycle(mesh.n_vertices(), 0);
      for (const unsigned int v : cycle)
        on_cycle[v] = 1;
      std::vector<std::array<unsigned int, 3>> kept;
      for (const auto &t : current.triangles)
        if (!on_cycle[t[0]] && !on_cycle[t[1]] && !on_cycle[t[2]])
          kept.push_back(t);
      report.faces_removed_at_handles += current.triangles.size() - kept.size();
      current.triangles.swap(kept);
      ++report.handles_cut;
    }
  }



  SurfaceMesh
  cut_by_plane(const SurfaceMesh &surface,
               const unsigned int axis,
               const double       position,
               const bool         keep_lower)
  {
    SurfaceMesh out;
    out.vertices    = surface.vertices;
    const auto side = [&](const unsigned int v)
    {
      const double s
        = (surface.vertices[v][axis] - position) * (keep_lower ? -1. : 1.);
      return s > 0 ? 1 : (s < 0 ? -1 : 0); // 1: kept side
    };
    std::unordered_map<unsigned long long, unsigned int> crossing;
    const auto cross = [&](const unsigned int a, const unsigned int b)
    {
      const unsigned long long key
        = (unsigned long long)(std::min(a, b)) * surface.vertices.size()
          + std::max(a, b);
      const auto it = crossing.find(key);
      if (it != crossing.end())
        return it->second;
      dealii::Point<3> x = plane_crossing(surface.vertices[a],
                                          surface.vertices[b],
                                          axis,
                                          position);
      x[axis]            = position;
      out.vertices.push_back(x);
      return crossing[key] = out.vertices.size() - 1;
    };
    for (const auto &t : surface.triangles)
    {
      // Clip the triangle to the kept half-space (Sutherland-Hodgman).
      std::vector<unsigned int> polygon;
      for (unsigned int k = 0; k < 3; ++k)
      {
        const unsigned int a = t[k], b = t[(k + 1) % 3];
        if (side(a) >= 0)
          polygon.push_back(a);
        if (side(a) * side(b) < 0)
          polygon.push_back(cross(a, b));
      }
      const bool strictly_kept
        = side(t[0]) > 0 || side(t[1]) > 0 || side(t[2]) > 0;
      if (!strictly_kept || polygon.size() < 3)
        continue;
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
        out.triangles.push_back({{polygon[0], polygon[k], polygon[k + 1]}});
    }
    return out;
  }



  double
  fit_mid_plane(const TriangleMesh &mesh, const unsigned int axis)
  {
    const auto   box = mesh.bounding_box();
    const double lo = box.first[axis], extent = box.second[axis] - lo;
    double       best   = lo + 0.5 * extent;
    double       length = std::numeric_limits<double>::max();
    for (unsigned int i = 0; i <= 80; ++i)
    {
      const double x = lo + (0.3 + 0.4 * i / 80.) * extent;
      const double l = section_length(mesh, axis, x);
      if (l < length)
      {
        length = l;
        best   = x;
      }
    }
    return best;
  }
} // namespace sulcus
