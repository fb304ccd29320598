// TriangleMesh: construction, adjacency and geometric queries. Cleaning,
// splitting pinched vertices and orientation are in triangle_mesh_repair.cc.

#include <sulcus/base/disjoint_sets.h>
#include <sulcus/surface/triangle_mesh.h>

#include "half_edges.h"

#include <algorithm>

namespace sulcus
{
  namespace internal
  {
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
  } // namespace internal



  using internal::for_each_edge;
  using internal::sorted_half_edges;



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
