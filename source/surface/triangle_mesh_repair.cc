// The repair part of TriangleMesh: cleaning the input (degenerate,
// duplicate and non-manifold faces, small components, unused vertices),
// splitting pinched vertices and orienting the faces consistently.

#include <sulcus/base/disjoint_sets.h>
#include <sulcus/base/input_error.h>
#include <sulcus/surface/triangle_mesh.h>

#include "half_edges.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>

namespace sulcus
{
  using internal::for_each_edge;
  using internal::sorted_half_edges;

  namespace
  {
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
} // namespace sulcus
