#include <sulcus/base/input_error.h>
#include <sulcus/surface/surface_checks.h>
#include <sulcus/surface/triangle_intersections.h>
#include <sulcus/surface/triangle_mesh.h>

#include <algorithm>
#include <map>

namespace sulcus
{
  unsigned int
  weld_coincident_vertices(SurfaceMesh &surface)
  {
    std::map<std::array<double, 3>, unsigned int> first;
    std::vector<unsigned int>     renumber(surface.vertices.size());
    std::vector<dealii::Point<3>> kept;
    for (unsigned int v = 0; v < surface.vertices.size(); ++v)
    {
      const auto &p = surface.vertices[v];
      const auto [it, inserted]
        = first.emplace(std::array<double, 3>{{p[0], p[1], p[2]}}, kept.size());
      if (inserted)
        kept.push_back(p);
      renumber[v] = it->second;
    }
    const unsigned int merged = surface.vertices.size() - kept.size();
    if (merged == 0)
      return 0;
    surface.vertices = std::move(kept);
    for (auto &t : surface.triangles)
      for (auto &v : t)
        v = renumber[v];
    return merged;
  }



  ClosedSurface
  check_closed_surface(const SurfaceMesh         &input,
                       const std::string         &file,
                       const SurfaceRepairOptions &options)
  {
    ClosedSurface result;
    SurfaceMesh   surface = input;
    if (const unsigned int n = weld_coincident_vertices(surface))
      result.report.push_back(std::to_string(n)
                              + " duplicated vertices merged");

    TriangleMesh::Options mesh_options;
    static_cast<SurfaceRepairOptions &>(mesh_options) = options;
    mesh_options.orient_outwards                      = true;
    const TriangleMesh mesh(surface, file, mesh_options);
    for (const auto &w : mesh.repair_report().warnings())
      result.report.push_back(w);

    if (mesh.n_components() > 1)
      throw InputError(file,
                       0,
                       "the surface has " + std::to_string(mesh.n_components())
                         + " large components (each more than "
                         + std::to_string(
                           int(100 * options.min_component_fraction + 0.5))
                         + " % of the largest); " + options.keep_hint);
    if (!mesh.closed())
    {
      const auto &e = mesh.boundary_edges().front();
      throw InputError(file,
                       0,
                       "the surface is open: "
                         + std::to_string(mesh.n_boundary_edges())
                         + " edges with one face, in "
                         + std::to_string(mesh.n_boundary_loops())
                         + " holes (one between vertices "
                         + std::to_string(mesh.input_index(e.first)) + " and "
                         + std::to_string(mesh.input_index(e.second))
                         + "); only a closed surface bounds a volume");
    }
    result.genus = mesh.genus();
    if (result.genus != 0)
      result.report.push_back("genus " + std::to_string(result.genus)
                              + " (handles are meshed as they are)");

    const auto crossings
      = intersecting_triangle_pairs(mesh.vertices(), mesh.triangles());
    if (!crossings.empty())
    {
      const auto corner = [&](unsigned int f)
      {
        const auto &t = mesh.face(f);
        return "(" + std::to_string(mesh.input_index(t[0])) + ", "
               + std::to_string(mesh.input_index(t[1])) + ", "
               + std::to_string(mesh.input_index(t[2])) + ")";
      };
      throw InputError(file,
                       0,
                       "the surface intersects itself: "
                         + std::to_string(crossings.size())
                         + " pairs of faces cross, e.g. the faces with "
                           "vertices "
                         + corner(crossings.front().first) + " and "
                         + corner(crossings.front().second));
    }

    result.vertices  = mesh.vertices();
    result.triangles = mesh.triangles();
    return result;
  }
} // namespace sulcus
