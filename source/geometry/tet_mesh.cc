#include <sulcus/base/disjoint_sets.h>
#include <sulcus/base/input_error.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/tet_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace sulcus
{
  double
  signed_volume_6(const TetMesh &mesh, const std::array<unsigned int, 4> &t)
  {
    const Point<3> &a = mesh.vertices[t[0]];
    return cross_product_3d(mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a)
           * (mesh.vertices[t[3]] - a);
  }



  double
  volume(const TetMesh &mesh)
  {
    double v = 0.;
    for (const auto &t : mesh.tetrahedra)
      v += signed_volume_6(mesh, t) / 6.;
    return v;
  }



  bool
  orient_tetrahedra(TetMesh &mesh, const std::string &source)
  {
    if (mesh.tetrahedra.empty())
      throw InputError(source, 0, "the mesh has no tetrahedra");
    for (std::size_t i = 0; i < mesh.tetrahedra.size(); ++i)
      for (const unsigned int v : mesh.tetrahedra[i])
        if (v >= mesh.vertices.size())
          throw InputError(source,
                           0,
                           "tetrahedron " + std::to_string(i + 1)
                             + " names vertex " + std::to_string(v + 1)
                             + ", but the mesh has "
                             + std::to_string(mesh.vertices.size())
                             + " vertices");

    // "Zero" relative to the cube of the tetrahedron's longest edge, so that
    // the test does not depend on the units of the file.
    std::size_t n_negative = 0, first_negative = 0, first_positive = 0;
    std::size_t n_positive = 0;
    for (std::size_t i = 0; i < mesh.tetrahedra.size(); ++i)
    {
      const auto &t       = mesh.tetrahedra[i];
      double      longest = 0.;
      for (unsigned int a = 0; a < 4; ++a)
        for (unsigned int b = a + 1; b < 4; ++b)
          longest = std::max(longest,
                             mesh.vertices[t[a]].distance(mesh.vertices[t[b]]));
      const double v6 = signed_volume_6(mesh, t);
      if (!(std::abs(v6) > 1e-10 * std::pow(longest, 3)))
        throw InputError(source,
                         0,
                         "tetrahedron " + std::to_string(i + 1)
                           + " has zero volume (its four vertices lie in "
                             "one plane)");
      if (v6 < 0.)
      {
        if (n_negative++ == 0)
          first_negative = i;
      }
      else if (n_positive++ == 0)
        first_positive = i;
    }
    if (n_negative > 0 && n_positive > 0)
    {
      const bool        few_negative = n_negative <= n_positive;
      const std::size_t odd = few_negative ? first_negative : first_positive;
      throw InputError(source,
                       0,
                       "the mesh is tangled: tetrahedron "
                         + std::to_string(odd + 1) + " is inverted against "
                         + std::to_string(std::max(n_negative, n_positive))
                         + " of the " + std::to_string(mesh.tetrahedra.size())
                         + " tetrahedra ("
                         + std::to_string(std::min(n_negative, n_positive))
                         + " inverted)");
    }
    if (n_negative == 0)
      return false;
    for (auto &t : mesh.tetrahedra)
      std::swap(t[1], t[2]);
    return true;
  }



  namespace
  {
    /** Number of vertices two tetrahedra share. */
    unsigned int
    shared_vertices(const std::array<unsigned int, 4> &a,
                    const std::array<unsigned int, 4> &b)
    {
      unsigned int n = 0;
      for (const unsigned int u : a)
        for (const unsigned int w : b)
          n += (u == w);
      return n;
    }

    /**
     * Mark for removal all but the largest face-connected group of the
     * tetrahedra @p star (which all contain one vertex or edge); returns
     * whether there was more than one group.
     */
    bool
    mark_extra_groups(const std::vector<std::array<unsigned int, 4>> &tets,
                      const std::vector<unsigned int>                &star,
                      std::vector<char>                              &remove)
    {
      if (star.size() < 2)
        return false;
      DisjointSets groups(star.size());
      for (unsigned int i = 0; i < star.size(); ++i)
        for (unsigned int j = i + 1; j < star.size(); ++j)
          if (shared_vertices(tets[star[i]], tets[star[j]]) == 3)
            groups.join(i, j);
      std::map<unsigned int, unsigned int> size;
      for (unsigned int i = 0; i < star.size(); ++i)
        ++size[groups.find(i)];
      if (size.size() < 2)
        return false;
      unsigned int largest = size.begin()->first;
      for (const auto &[root, n] : size)
        if (n > size[largest])
          largest = root;
      for (unsigned int i = 0; i < star.size(); ++i)
        if (groups.find(i) != largest)
          remove[star[i]] = 1;
      return true;
    }
  } // namespace



  unsigned int
  remove_pinched_tetrahedra(TetMesh &mesh)
  {
    unsigned int removed = 0;
    for (bool changed = true; changed;)
    {
      changed = false;
      std::vector<std::vector<unsigned int>> vertex_tets(mesh.vertices.size());
      for (unsigned int t = 0; t < mesh.tetrahedra.size(); ++t)
        for (const unsigned int v : mesh.tetrahedra[t])
          vertex_tets[v].push_back(t);
      std::vector<char>         remove(mesh.tetrahedra.size(), 0);
      std::vector<unsigned int> star;
      for (unsigned int v = 0; v < mesh.vertices.size(); ++v)
      {
        changed |= mark_extra_groups(mesh.tetrahedra, vertex_tets[v], remove);
        // The edges (v, w), w > v, through the tetrahedra at v.
        std::map<unsigned int, std::vector<unsigned int>> edge_tets;
        for (const unsigned int t : vertex_tets[v])
          for (const unsigned int w : mesh.tetrahedra[t])
            if (w > v)
              edge_tets[w].push_back(t);
        for (const auto &[w, tets] : edge_tets)
          changed |= mark_extra_groups(mesh.tetrahedra, tets, remove);
      }
      if (!changed)
        break;
      std::vector<std::array<unsigned int, 4>> kept;
      for (unsigned int t = 0; t < mesh.tetrahedra.size(); ++t)
        if (!remove[t])
          kept.push_back(mesh.tetrahedra[t]);
        else
          ++removed;
      mesh.tetrahedra = std::move(kept);
    }

    // Drop the vertices no tetrahedron uses any more.
    std::vector<unsigned int> number(mesh.vertices.size(),
                                     numbers::invalid_unsigned_int);
    std::vector<Point<3>>     used;
    for (auto &t : mesh.tetrahedra)
      for (auto &v : t)
      {
        if (number[v] == numbers::invalid_unsigned_int)
        {
          number[v] = used.size();
          used.push_back(mesh.vertices[v]);
        }
        v = number[v];
      }
    mesh.vertices = std::move(used);
    return removed;
  }



  std::pair<unsigned int, double>
  remove_boundary_caps(TetMesh &mesh)
  {
    std::map<std::array<unsigned int, 3>, unsigned int> face_count;
    const auto face_key = [](const std::array<unsigned int, 4> &t, unsigned k)
    {
      std::array<unsigned int, 3> key{
        {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]}};
      std::sort(key.begin(), key.end());
      return key;
    };
    for (const auto &t : mesh.tetrahedra)
      for (unsigned int k = 0; k < 4; ++k)
        ++face_count[face_key(t, k)];
    std::vector<std::array<unsigned int, 4>> kept;
    std::pair<unsigned int, double>          removed{0, 0.};
    for (const auto &t : mesh.tetrahedra)
    {
      unsigned int outside = 0;
      for (unsigned int k = 0; k < 4; ++k)
        outside += face_count[face_key(t, k)] == 1;
      if (outside >= 2)
      {
        ++removed.first;
        removed.second += std::abs(signed_volume_6(mesh, t)) / 6.;
      }
      else
        kept.push_back(t);
    }
    mesh.tetrahedra = std::move(kept);
    return removed;
  }



  void
  split_into_hexahedra(const TetMesh            &mesh,
                       std::vector<Point<3>>    &vertices,
                       std::vector<CellData<3>> &cells)
  {
    vertices = mesh.vertices;
    cells.clear();
    cells.reserve(4 * mesh.tetrahedra.size());

    // One new vertex per edge, per face and per tetrahedron, found by the
    // sorted vertex numbers of the entity, so that neighbours share them.
    std::map<std::array<unsigned int, 2>, unsigned int> edge_vertex;
    std::map<std::array<unsigned int, 3>, unsigned int> face_vertex;
    const auto add_point = [&vertices](const Point<3> &p)
    {
      vertices.push_back(p);
      return static_cast<unsigned int>(vertices.size() - 1);
    };
    const auto edge = [&](unsigned int a, unsigned int b)
    {
      const std::array<unsigned int, 2> key{{std::min(a, b), std::max(a, b)}};
      const auto                        it = edge_vertex.find(key);
      if (it != edge_vertex.end())
        return it->second;
      return edge_vertex[key]
             = add_point(Point<3>((mesh.vertices[a] + mesh.vertices[b]) / 2.));
    };
    const auto face = [&](unsigned int a, unsigned int b, unsigned int c)
    {
      std::array<unsigned int, 3> key{{a, b, c}};
      std::sort(key.begin(), key.end());
      const auto it = face_vertex.find(key);
      if (it != face_vertex.end())
        return it->second;
      return face_vertex[key] = add_point(Point<3>(
               (mesh.vertices[a] + mesh.vertices[b] + mesh.vertices[c]) / 3.));
    };

    for (const auto &t : mesh.tetrahedra)
    {
      Point<3> centre;
      for (const unsigned int v : t)
        centre += mesh.vertices[v] / 4.;
      const unsigned int o = add_point(centre);
      // Corner a with the other three (b, c, d) in an order that keeps
      // (b - a, c - a, d - a) right-handed: even permutations of t.
      static constexpr unsigned int corners[4][4]
        = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 0, 1, 3}, {3, 0, 2, 1}};
      for (const auto &k : corners)
      {
        const unsigned int a = t[k[0]], b = t[k[1]], c = t[k[2]], d = t[k[3]];
        CellData<3>        cell;
        // Lexicographic: x along a->b, y along a->c, z along a->d.
        cell.vertices = {a,
                         edge(a, b),
                         edge(a, c),
                         face(a, b, c),
                         edge(a, d),
                         face(a, b, d),
                         face(a, c, d),
                         o};
        cells.push_back(cell);
      }
    }
  }



  std::vector<char>
  boundary_vertices(const std::vector<CellData<3>> &cells,
                    const unsigned int              n_vertices)
  {
    std::map<std::array<unsigned int, 4>, unsigned int> count;
    for (const auto &c : cells)
      for (const unsigned int f : GeometryInfo<3>::face_indices())
      {
        std::array<unsigned int, 4> key;
        for (unsigned int i = 0; i < 4; ++i)
          key[i] = c.vertices[GeometryInfo<3>::face_to_cell_vertices(f, i)];
        std::sort(key.begin(), key.end());
        ++count[key];
      }
    std::vector<char> on_boundary(n_vertices, 0);
    for (const auto &[key, n] : count)
      if (n == 1)
        for (const unsigned int v : key)
          on_boundary[v] = 1;
    return on_boundary;
  }



  std::vector<std::vector<unsigned int>>
  cells_at_vertices(const std::vector<CellData<3>> &cells,
                    const unsigned int              n_vertices)
  {
    std::vector<std::vector<unsigned int>> around(n_vertices);
    for (unsigned int c = 0; c < cells.size(); ++c)
      for (const unsigned int v : cells[c].vertices)
        around[v].push_back(c);
    return around;
  }



  double
  worst_scaled_jacobian(const std::vector<unsigned int> &around,
                        const std::vector<CellData<3>>  &cells,
                        const std::vector<Point<3>>     &vertices)
  {
    double worst = 1.;
    for (const unsigned int c : around)
    {
      std::array<Point<3>, 8> corners;
      for (unsigned int k = 0; k < 8; ++k)
        corners[k] = vertices[cells[c].vertices[k]];
      worst = std::min(worst, scaled_jacobian<3>(corners));
    }
    return worst;
  }



  double
  smooth_hexahedra(std::vector<Point<3>>          &vertices,
                   const std::vector<CellData<3>> &cells,
                   const unsigned int              passes)
  {
    const auto fixed  = boundary_vertices(cells, vertices.size());
    const auto around = cells_at_vertices(cells, vertices.size());
    std::vector<std::vector<unsigned int>> neighbours(vertices.size());
    for (const auto &c : cells)
      for (unsigned int l = 0; l < GeometryInfo<3>::lines_per_cell; ++l)
      {
        const unsigned int a
          = c.vertices[GeometryInfo<3>::line_to_cell_vertices(l, 0)];
        const unsigned int b
          = c.vertices[GeometryInfo<3>::line_to_cell_vertices(l, 1)];
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
      }
    for (auto &n : neighbours)
    {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }

    for (unsigned int pass = 0; pass < passes; ++pass)
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (!fixed[v] && !neighbours[v].empty())
        {
          Point<3> mean;
          for (const unsigned int w : neighbours[v])
            mean += vertices[w] / double(neighbours[v].size());
          const double before
            = worst_scaled_jacobian(around[v], cells, vertices);
          const Point<3> old = vertices[v];
          vertices[v]        = mean;
          if (worst_scaled_jacobian(around[v], cells, vertices) <= before)
            vertices[v] = old;
        }

    double worst = 1.;
    for (unsigned int v = 0; v < vertices.size(); ++v)
      worst
        = std::min(worst, worst_scaled_jacobian(around[v], cells, vertices));
    return worst;
  }
} // namespace sulcus
