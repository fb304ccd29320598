#include <sulcus/base/disjoint_sets.h>
#include <sulcus/base/input_error.h>
#include <sulcus/surface/triangle_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace sulcus
{
  namespace
  {
    /** An edge of a face, a -> b in the face's orientation. */
    struct HalfEdge
    {
      unsigned int lo, hi, face;
      bool         forward; // a == lo
    };

    /**
     * The half-edges of @p faces sorted so that those of one edge are
     * contiguous; one call serves cleaning, orientation and adjacency.
     */
    std::vector<HalfEdge>
    sorted_half_edges(const std::vector<std::array<unsigned int, 3>> &faces)
    {
      // Counting sort by the lower vertex, then a small sort of each bucket
      // by the higher one: linear in practice, several times faster than
      // one comparison sort of all half-edges on million-face meshes.
      unsigned int n_vertices = 0;
      for (const auto &t : faces)
        n_vertices = std::max({n_vertices, t[0] + 1, t[1] + 1, t[2] + 1});
      std::vector<unsigned int> start(n_vertices + 1, 0);
      for (const auto &t : faces)
        for (unsigned int e = 0; e < 3; ++e)
          ++start[std::min(t[e], t[(e + 1) % 3]) + 1];
      for (unsigned int v = 0; v < n_vertices; ++v)
        start[v + 1] += start[v];
      std::vector<HalfEdge>     h(3 * faces.size());
      std::vector<unsigned int> fill(start.begin(), start.end() - 1);
      for (unsigned int f = 0; f < faces.size(); ++f)
        for (unsigned int e = 0; e < 3; ++e)
        {
          const unsigned int a = faces[f][e], b = faces[f][(e + 1) % 3];
          h[fill[std::min(a, b)]++]
            = {std::min(a, b), std::max(a, b), f, a < b};
        }
      for (unsigned int v = 0; v < n_vertices; ++v)
        std::sort(h.begin() + start[v],
                  h.begin() + start[v + 1],
                  [](const HalfEdge &x, const HalfEdge &y)
                  { return x.hi < y.hi; });
      return h;
    }

    /** Calls @p f(begin, end) for each group of half-edges of one edge. */
    template <typename Function>
    void
    for_each_edge(const std::vector<HalfEdge> &h, const Function &f)
    {
      for (std::size_t i = 0; i < h.size();)
      {
        std::size_t j = i + 1;
        while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi)
          ++j;
        f(i, j);
        i = j;
      }
    }

    double
    triangle_area(const std::vector<dealii::Point<3>> &p,
                  const std::array<unsigned int, 3>   &f)
    {
      return 0.5
             * dealii::cross_product_3d(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]])
                 .norm();
    }
  } // namespace



  std::vector<std::string>
  MeshRepairReport::warnings() const
  {
    std::vector<std::string> w;
    const auto               add = [&](const unsigned int n, const char *what)
    {
      if (n > 0)
        w.push_back(std::to_string(n) + " " + what);
    };
    add(degenerate_faces, "degenerate faces (a repeated vertex) dropped");
    add(duplicate_faces, "duplicate faces dropped");
    if (non_manifold_edges > 0)
      w.push_back(std::to_string(non_manifold_edges)
                  + " non-manifold edges repaired by dropping "
                  + std::to_string(non_manifold_faces) + " faces");
    if (dropped_components > 0)
      w.push_back(std::to_string(dropped_components)
                  + " small components dropped ("
                  + std::to_string(dropped_component_faces) + " faces)");
    add(unused_vertices, "vertices not used by any face dropped");
    add(split_vertices,
        "pinched vertices (several fans of faces) split into one copy per "
        "fan");
    add(flipped_faces, "faces flipped to orient the surface outwards");
    return w;
  }



  TriangleMesh::TriangleMesh(const SurfaceMesh &surface,
                             const std::string &source)
      : TriangleMesh(surface, source, Options())
  {
  }



  TriangleMesh::TriangleMesh(const SurfaceMesh &surface,
                             const std::string &source,
                             const Options     &options)
      : source_name(source)
      , n_input(surface.vertices.size())
  {
    clean(surface, options);
    orient(options.orient_outwards);
    build_adjacency();
  }



  void
  TriangleMesh::clean(const SurfaceMesh &surface, const Options &options)
  {
    if (surface.triangles.empty())
      throw InputError(source_name, 0, "no faces");
    for (unsigned int v = 0; v < surface.vertices.size(); ++v)
      for (unsigned int d = 0; d < 3; ++d)
        if (!std::isfinite(surface.vertices[v][d]))
          throw InputError(source_name,
                           0,
                           "vertex " + std::to_string(v)
                             + " has a non-finite coordinate");

    // Degenerate and duplicate triangles.
    std::vector<std::array<unsigned int, 3>> kept;
    kept.reserve(surface.triangles.size());
    for (const auto &t : surface.triangles)
    {
      for (const unsigned int v : t)
        if (v >= surface.vertices.size())
          throw InputError(source_name,
                           0,
                           "a face refers to vertex " + std::to_string(v)
                             + ", but there are "
                             + std::to_string(surface.vertices.size())
                             + " vertices");
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        ++report.degenerate_faces;
      else
        kept.push_back(t);
    }
    // One sort of the half-edges serves duplicates, non-manifold edges and
    // components; faces are only marked here and removed at the end.
    const auto        h = sorted_half_edges(kept);
    std::vector<char> drop(kept.size(), 0);
    const auto        same_vertices = [&](unsigned int f, unsigned int g)
    {
      auto a = kept[f], b = kept[g];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      return a == b;
    };
    for_each_edge(h,
                  [&](const std::size_t b, const std::size_t e)
                  {
                    for (std::size_t i = b; i < e; ++i)
                      for (std::size_t j = i + 1; j < e; ++j)
                        if (same_vertices(h[i].face, h[j].face))
                          drop[std::max(h[i].face, h[j].face)] = 1;
                  });
    report.duplicate_faces = std::count(drop.begin(), drop.end(), 1);

    // The faces of an edge that are still kept.
    std::vector<unsigned int> live;
    const auto                live_faces = [&](std::size_t b, std::size_t e)
    {
      live.clear();
      for (std::size_t i = b; i < e; ++i)
        if (!drop[h[i].face])
          live.push_back(h[i].face);
      return live.size();
    };

    // Non-manifold edges: refuse, or keep the two largest faces.
    unsigned int n_bad = 0;
    for_each_edge(h,
                  [&](const std::size_t b, const std::size_t e)
                  { n_bad += (live_faces(b, e) > 2); });
    for_each_edge(
      h,
      [&](const std::size_t b, const std::size_t e)
      {
        if (live_faces(b, e) <= 2)
          return;
        if (!options.repair_non_manifold)
          throw InputError(
            source_name,
            0,
            "the edge between vertices " + std::to_string(h[b].lo) + " and "
              + std::to_string(h[b].hi) + " is shared by "
              + std::to_string(live.size())
              + " faces, so the surface is not a manifold there ("
              + std::to_string(n_bad) + " such edges); " + options.repair_hint);
        ++report.non_manifold_edges;
        std::vector<std::pair<double, unsigned int>> by_area;
        for (const unsigned int f : live)
          by_area.emplace_back(-triangle_area(surface.vertices, kept[f]), f);
        std::sort(by_area.begin(), by_area.end());
        for (std::size_t i = 2; i < by_area.size(); ++i)
        {
          drop[by_area[i].second] = 1;
          ++report.non_manifold_faces;
        }
      });
    if (std::count(drop.begin(), drop.end(), 0) == 0)
      throw InputError(source_name,
                       0,
                       "no faces left after removing "
                       "degenerate and duplicate faces");

    // Small components (connected through edges).
    {
      DisjointSets sets(kept.size());
      for_each_edge(h,
                    [&](const std::size_t b, const std::size_t e)
                    {
                      live_faces(b, e);
                      for (std::size_t i = 1; i < live.size(); ++i)
                        sets.join(live[0], live[i]);
                    });
      std::vector<unsigned int> size(kept.size(), 0);
      for (unsigned int f = 0; f < kept.size(); ++f)
        if (!drop[f])
          ++size[sets.find(f)];
      const unsigned int largest_root
        = std::max_element(size.begin(), size.end()) - size.begin();
      const unsigned int                       largest = size[largest_root];
      std::vector<std::array<unsigned int, 3>> big;
      for (unsigned int f = 0; f < kept.size(); ++f)
      {
        if (drop[f])
          continue;
        const unsigned int root = sets.find(f);
        const bool         keep
          = options.keep_largest_only
              ? root == largest_root
              : size[root] >= options.min_component_fraction * largest;
        if (keep)
          big.push_back(kept[f]);
        else
        {
          ++report.dropped_component_faces;
          if (root == f)
            ++report.dropped_components;
        }
      }
      kept.swap(big);
    }

    // Renumber the vertices that are used, keeping the input order.
    std::vector<char> used(surface.vertices.size(), 0);
    for (const auto &t : kept)
      for (const unsigned int v : t)
        used[v] = 1;
    std::vector<unsigned int> new_number(surface.vertices.size(),
                                         dealii::numbers::invalid_unsigned_int);
    for (unsigned int v = 0; v < surface.vertices.size(); ++v)
      if (used[v])
      {
        new_number[v] = points.size();
        points.push_back(surface.vertices[v]);
        input_numbers.push_back(v);
      }
    report.unused_vertices = surface.vertices.size() - points.size();
    for (auto &t : kept)
      for (auto &v : t)
        v = new_number[v];
    faces.swap(kept);
    split_pinched_vertices();
  }



  void
  TriangleMesh::split_pinched_vertices()
  {
    // A vertex whose faces form several fans (two cones touching at their
    // tips, two boundary loops meeting at a point) gets one copy per fan, so
    // that boundary loops, genus and one-rings are those of a manifold.
    const unsigned int        nv = points.size();
    std::vector<unsigned int> start(nv + 1, 0), list(3 * faces.size());
    for (const auto &t : faces)
      for (const unsigned int v : t)
        ++start[v + 1];
    for (unsigned int v = 0; v < nv; ++v)
      start[v + 1] += start[v];
    std::vector<unsigned int> fill(start.begin(), start.end() - 1);
    for (unsigned int f = 0; f < faces.size(); ++f)
      for (const unsigned int v : faces[f])
        list[fill[v]++] = f;

    const auto shares_edge_at
      = [&](const unsigned int v, const unsigned int f, const unsigned int g)
    {
      for (const unsigned int a : faces[f])
        for (const unsigned int b : faces[g])
          if (a == b && a != v)
            return true;
      return false;
    };
    for (unsigned int v = 0; v < nv; ++v)
    {
      const unsigned int n = start[v + 1] - start[v];
      if (n < 2)
        continue;
      DisjointSets fans(n);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = i + 1; j < n; ++j)
          if (shares_edge_at(v, list[start[v] + i], list[start[v] + j]))
            fans.join(i, j);
      const unsigned int        first = fans.find(0);
      std::vector<unsigned int> copy(n, dealii::numbers::invalid_unsigned_int);
      bool                      split = false;
      for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int root = fans.find(i);
        if (root == first)
          continue;
        if (copy[root] == dealii::numbers::invalid_unsigned_int)
        {
          copy[root] = points.size();
          points.push_back(points[v]);
          input_numbers.push_back(input_numbers[v]);
        }
        for (auto &w : faces[list[start[v] + i]])
          if (w == v)
            w = copy[root];
        split = true;
      }
      report.split_vertices += split;
    }
  }



  void
  TriangleMesh::orient(const bool outwards)
  {
    // Propagate one orientation across each edge-connected piece: two faces
    // sharing an edge agree when they run through it in opposite directions.
    const auto                h = sorted_half_edges(faces);
    std::vector<char>         flip(faces.size(), 0), seen(faces.size(), 0);
    std::vector<unsigned int> adjacency_start(faces.size() + 1, 0);
    std::vector<std::pair<unsigned int, bool>> adjacency; // (face, same dir)
    for_each_edge(h,
                  [&](const std::size_t b, const std::size_t e)
                  {
                    if (e - b == 2)
                    {
                      ++adjacency_start[h[b].face + 1];
                      ++adjacency_start[h[b + 1].face + 1];
                    }
                  });
    for (unsigned int f = 0; f < faces.size(); ++f)
      adjacency_start[f + 1] += adjacency_start[f];
    adjacency.resize(adjacency_start.back());
    {
      std::vector<unsigned int> fill(adjacency_start.begin(),
                                     adjacency_start.end() - 1);
      for_each_edge(h,
                    [&](const std::size_t b, const std::size_t e)
                    {
                      if (e - b == 2)
                      {
                        const bool same = h[b].forward == h[b + 1].forward;
                        adjacency[fill[h[b].face]++] = {h[b + 1].face, same};
                        adjacency[fill[h[b + 1].face]++] = {h[b].face, same};
                      }
                    });
    }

    std::vector<unsigned int> piece;
    components = 0;
    for (unsigned int start = 0; start < faces.size(); ++start)
    {
      if (seen[start])
        continue;
      ++components;
      piece.clear();
      std::queue<unsigned int> queue;
      queue.push(start);
      seen[start] = 1;
      while (!queue.empty())
      {
        const unsigned int f = queue.front();
        queue.pop();
        piece.push_back(f);
        for (unsigned int i = adjacency_start[f]; i < adjacency_start[f + 1];
             ++i)
        {
          const auto [g, same] = adjacency[i];
          const char want      = flip[f] ^ char(same);
          if (!seen[g])
          {
            seen[g] = 1;
            flip[g] = want;
            queue.push(g);
          }
          else if (flip[g] != want)
            throw InputError(source_name,
                             0,
                             "the surface is not orientable (a Moebius-like "
                             "band through face "
                               + std::to_string(f) + ")");
        }
      }

      // Outwards: positive signed volume about the piece's centroid.
      dealii::Tensor<1, 3> centroid;
      for (const unsigned int f : piece)
        for (const unsigned int v : faces[f])
          centroid += points[v];
      centroid /= 3. * piece.size();
      double volume6 = 0;
      for (const unsigned int f : piece)
      {
        auto t = faces[f];
        if (flip[f])
          std::swap(t[1], t[2]);
        volume6 += dealii::scalar_product(
          points[t[0]] - dealii::Point<3>(centroid),
          dealii::cross_product_3d(points[t[1]] - points[t[0]],
                                   points[t[2]] - points[t[0]]));
      }
      // Or, when asked to keep the file's orientation, flip the minority.
      unsigned int flipped = 0;
      for (const unsigned int f : piece)
        flipped += flip[f];
      if (outwards ? volume6 < 0 : 2 * flipped > piece.size())
        for (const unsigned int f : piece)
          flip[f] ^= 1;
    }
    for (unsigned int f = 0; f < faces.size(); ++f)
      if (flip[f])
      {
        std::swap(faces[f][1], faces[f][2]);
        ++report.flipped_faces;
      }
  }



  void
  TriangleMesh::build_adjacency()
  {
    const unsigned int nv = points.size();
    const auto         h  = sorted_half_edges(faces);

    std::vector<unsigned int>                          degree(nv, 0);
    std::vector<std::pair<unsigned int, unsigned int>> edges;
    std::vector<std::pair<unsigned int, unsigned int>> boundary;
    for_each_edge(h,
                  [&](const std::size_t b, const std::size_t e)
                  {
                    edges.emplace_back(h[b].lo, h[b].hi);
                    ++degree[h[b].lo];
                    ++degree[h[b].hi];
                    if (e - b == 1) // in the direction of its face
                      boundary.push_back(h[b].forward
                                           ? std::make_pair(h[b].lo, h[b].hi)
                                           : std::make_pair(h[b].hi, h[b].lo));
                  });
    edge_count          = edges.size();
    boundary_edge_count = boundary.size();
    boundary_half_edges = boundary;

    neighbour_start.assign(nv + 1, 0);
    for (unsigned int v = 0; v < nv; ++v)
      neighbour_start[v + 1] = neighbour_start[v] + degree[v];
    neighbour_list.resize(neighbour_start[nv]);
    std::vector<unsigned int> fill(neighbour_start.begin(),
                                   neighbour_start.end() - 1);
    for (const auto &[a, b] : edges)
    {
      neighbour_list[fill[a]++] = b;
      neighbour_list[fill[b]++] = a;
    }

    face_start.assign(nv + 1, 0);
    for (const auto &t : faces)
      for (const unsigned int v : t)
        ++face_start[v + 1];
    for (unsigned int v = 0; v < nv; ++v)
      face_start[v + 1] += face_start[v];
    face_list.resize(face_start[nv]);
    fill.assign(face_start.begin(), face_start.end() - 1);
    for (unsigned int f = 0; f < faces.size(); ++f)
      for (const unsigned int v : faces[f])
        face_list[fill[v]++] = f;

    boundary_vertex.assign(nv, 0);
    DisjointSets loops(nv);
    for (const auto &[a, b] : boundary)
    {
      boundary_vertex[a] = boundary_vertex[b] = 1;
      loops.join(a, b);
    }
    boundary_loops = 0;
    for (unsigned int v = 0; v < nv; ++v)
      if (boundary_vertex[v] && loops.find(v) == v)
        ++boundary_loops;
  }



  dealii::Tensor<1, 3>
  TriangleMesh::face_area_normal(const unsigned int f) const
  {
    const auto &t = faces[f];
    return dealii::cross_product_3d(points[t[1]] - points[t[0]],
                                    points[t[2]] - points[t[0]]);
  }



  dealii::Tensor<1, 3>
  TriangleMesh::vertex_normal(const unsigned int v) const
  {
    dealii::Tensor<1, 3> n;
    const auto [begin, end] = vertex_faces(v);
    for (auto f = begin; f != end; ++f)
      n += face_area_normal(*f);
    const double norm = n.norm();
    return norm > 0 ? n / norm : n;
  }



  std::vector<double>
  TriangleMesh::vertex_areas() const
  {
    std::vector<double> a(points.size(), 0.);
    for (unsigned int f = 0; f < faces.size(); ++f)
    {
      const double third = face_area_normal(f).norm() / 6.;
      for (const unsigned int v : faces[f])
        a[v] += third;
    }
    return a;
  }



  double
  TriangleMesh::area() const
  {
    double a = 0;
    for (unsigned int f = 0; f < faces.size(); ++f)
      a += 0.5 * face_area_normal(f).norm();
    return a;
  }



  double
  TriangleMesh::volume() const
  {
    // Divergence theorem about the box centre, which keeps round-off small
    // for meshes far from the origin.
    const auto             box = bounding_box();
    const dealii::Point<3> c   = 0.5 * (box.first + box.second);
    double                 v6  = 0;
    for (unsigned int f = 0; f < faces.size(); ++f)
      v6
        += dealii::scalar_product(points[faces[f][0]] - c, face_area_normal(f));
    return v6 / 6.;
  }



  std::pair<dealii::Point<3>, dealii::Point<3>>
  TriangleMesh::bounding_box() const
  {
    dealii::Point<3> lo = points[0], hi = points[0];
    for (const auto &p : points)
      for (unsigned int d = 0; d < 3; ++d)
      {
        lo[d] = std::min(lo[d], p[d]);
        hi[d] = std::max(hi[d], p[d]);
      }
    return {lo, hi};
  }



  void
  TriangleMesh::collect_rings(const unsigned int         v,
                              const unsigned int         rings,
                              std::vector<unsigned int> &result,
                              std::vector<char>         &marker) const
  {
    result.clear();
    result.push_back(v);
    marker[v]         = 1;
    std::size_t begin = 0;
    for (unsigned int r = 0; r < rings; ++r)
    {
      const std::size_t end = result.size();
      for (std::size_t i = begin; i < end; ++i)
      {
        const auto [nb, ne] = neighbours(result[i]);
        for (auto w = nb; w != ne; ++w)
          if (!marker[*w])
          {
            marker[*w] = 1;
            result.push_back(*w);
          }
      }
      begin = end;
    }
    for (const unsigned int w : result)
      marker[w] = 0;
  }



  void
  TriangleMesh::collect_radius(const unsigned int         v,
                               const double               radius,
                               std::vector<unsigned int> &result,
                               std::vector<char>         &marker) const
  {
    const double r2 = radius * radius;
    result.clear();
    result.push_back(v);
    marker[v] = 1;
    for (std::size_t i = 0; i < result.size(); ++i)
    {
      const auto [nb, ne] = neighbours(result[i]);
      for (auto w = nb; w != ne; ++w)
        if (!marker[*w])
        {
          marker[*w] = 1;
          if (points[*w].distance_square(points[v]) <= r2)
            result.push_back(*w);
        }
    }
    // Marked but rejected vertices must be cleared as well: walk again.
    for (std::size_t i = 0; i < result.size(); ++i)
    {
      const auto [nb, ne] = neighbours(result[i]);
      for (auto w = nb; w != ne; ++w)
        marker[*w] = 0;
    }
    marker[v] = 0;
  }
} // namespace sulcus
