// CGAL's Mesh_3 is the most expensive template code of the project to
// compile; it lives in this one file.
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/geometry/tet_mesher.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    using Kernel      = CGAL::Exact_predicates_inexact_constructions_kernel;
    using CgalPoint   = Kernel::Point_3;
    using CgalSurface = CGAL::Surface_mesh<CgalPoint>;
    using Domain
      = CGAL::Polyhedral_mesh_domain_with_features_3<Kernel, CgalSurface>;
    using Tr = CGAL::
      Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
    using C3t3     = CGAL::Mesh_complex_3_in_triangulation_3<Tr,
                                                         Domain::Corner_index,
                                                         Domain::Curve_index>;
    using Criteria = CGAL::Mesh_criteria_3<Tr>;

    CgalSurface
    to_cgal(const std::vector<Point<3>>                    &vertices,
            const std::vector<std::array<unsigned int, 3>> &triangles)
    {
      CgalSurface                            mesh;
      std::vector<CgalSurface::Vertex_index> index;
      index.reserve(vertices.size());
      for (const auto &p : vertices)
        index.push_back(mesh.add_vertex(CgalPoint(p[0], p[1], p[2])));
      for (const auto &t : triangles)
        mesh.add_face(index[t[0]], index[t[1]], index[t[2]]);
      return mesh;
    }

    void
    from_cgal(const CgalSurface                        &mesh,
              std::vector<Point<3>>                    &vertices,
              std::vector<std::array<unsigned int, 3>> &triangles)
    {
      vertices.clear();
      triangles.clear();
      std::map<CgalSurface::Vertex_index, unsigned int> number;
      for (const auto v : mesh.vertices())
      {
        const auto &p = mesh.point(v);
        number[v]     = vertices.size();
        vertices.emplace_back(p.x(), p.y(), p.z());
      }
      for (const auto f : mesh.faces())
      {
        std::array<unsigned int, 3> t;
        unsigned int                k = 0;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          if (k < 3)
            t[k++] = number[v];
        triangles.push_back(t);
      }
    }

    /**
     * The cell size field of Mesh_3 (a model of MeshDomainField_3): the
     * surface size within the fine band, then growing linearly with depth up
     * to the interior size.
     */
    class GradedSize
    {
    public:
      using FT    = Kernel::FT;
      using Index = Domain::Index;

      GradedSize(const SurfaceDistance<3> &distance,
                 const TetMesherSizes     &sizes)
          : distance(distance)
          , sizes(sizes)
      {
      }

      FT
      operator()(const CgalPoint &p, const int, const Index &) const
      {
        const double d = distance.distance(Point<3>(p.x(), p.y(), p.z()));
        const double s
          = sizes.surface + sizes.grading * std::max(0., d - sizes.fine_band);
        return std::min(s, sizes.interior);
      }

    private:
      const SurfaceDistance<3> &distance;
      const TetMesherSizes     &sizes;
    };

    /**
     * Sends what is written to a stream into a buffer until release() or
     * the end of the scope, whichever comes first.
     */
    class HeldStream
    {
    public:
      HeldStream(std::ostream &stream, std::ostringstream &buffer)
          : stream(stream)
          , original(stream.rdbuf(buffer.rdbuf()))
      {
      }

      ~HeldStream()
      {
        release();
      }

      void
      release() const
      {
        stream.rdbuf(original);
      }

    private:
      std::ostream   &stream;
      std::streambuf *original;
    };
  } // namespace



  TetMesh
  tetrahedralise(const std::vector<Point<3>>                    &vertices,
                 const std::vector<std::array<unsigned int, 3>> &triangles,
                 const TetMesherSizes                           &sizes)
  {
    CgalSurface surface = to_cgal(vertices, triangles);
    Domain      domain(surface);
    if (sizes.feature_angle > 0.)
      domain.detect_features(sizes.feature_angle);

    std::vector<std::array<Point<3>, 3>> simplices;
    simplices.reserve(triangles.size());
    for (const auto &t : triangles)
      simplices.push_back({{vertices[t[0]], vertices[t[1]], vertices[t[2]]}});
    SurfaceDistance<3> distance;
    distance.reinit(simplices);
    const GradedSize cell_size(distance, sizes);

    namespace params = CGAL::parameters;
    // A surface Delaunay ball of radius r carries a triangle with edges
    // about r*sqrt(3); the radius bound follows from the target edge.
    const double   radius = sizes.surface / std::sqrt(3.);
    const Criteria criteria(params::edge_size   = sizes.surface,
                            params::facet_angle = 25.,
                            params::facet_size  = radius,
                            params::facet_distance
                            = sizes.surface_distance_fraction * sizes.surface,
                            params::cell_radius_edge_ratio = 2.,
                            params::cell_size              = cell_size);
    // A manifold boundary: without it Mesh_3 may pinch thin parts of the
    // brain into edges and vertices shared by otherwise separate cells,
    // which p4est's balance cannot handle (it aborts). Then sliver
    // perturbation and exudation (sliver bound 0: improve the worst
    // dihedral angle as far as possible within the time limit). ODT
    // smoothing before them was tried: it doubled the meshing time and left
    // the worst hexahedron as bad (scaled Jacobian 0.035 against 0.046).
    const C3t3 c3t3 = [&]
    {
      // Where an assertion fails, CGAL announces the dump files it writes on
      // std::clog; that line is held back so that the error stays one line.
      std::ostringstream held;
      const HeldStream   hold(std::clog, held);
      try
      {
        C3t3 result = CGAL::make_mesh_3<C3t3>(
          domain,
          criteria,
          params::manifold(),
          params::no_odt(),
          params::perturb(params::time_limit = 20., params::sliver_bound = 0.),
          params::exude(params::time_limit = 20., params::sliver_bound = 0.));
        hold.release();
        std::clog << held.str();
        return result;
      }
      catch (const CGAL::Failure_exception &e)
      {
        hold.release();
        // CGAL's what() spans several lines (file, line, expression); its
        // explanation says what went wrong.
        std::string explanation
          = e.message().empty() ? e.expression() : e.message();
        std::replace(explanation.begin(), explanation.end(), '\n', ' ');
        while (!explanation.empty()
               && (explanation.back() == ' ' || explanation.back() == '.'))
          explanation.pop_back();
        if (std::filesystem::exists("dump-bug.mesh"))
          explanation += " (CGAL wrote its dump-bug.* files into the working "
                         "directory)";
        throw MesherFailure(explanation);
      }
    }();

    TetMesh                               mesh;
    std::map<Tr::Vertex_handle, unsigned> number;
    for (auto cell = c3t3.cells_in_complex_begin();
         cell != c3t3.cells_in_complex_end();
         ++cell)
    {
      std::array<unsigned int, 4> t;
      for (unsigned int k = 0; k < 4; ++k)
      {
        const auto v  = cell->vertex(k);
        const auto it = number.find(v);
        if (it != number.end())
          t[k] = it->second;
        else
        {
          const auto &p = v->point().point();
          t[k] = number[v] = mesh.vertices.size();
          mesh.vertices.emplace_back(p.x(), p.y(), p.z());
        }
      }
      mesh.tetrahedra.push_back(t);
    }
    return mesh;
  }



  void
  clip_closed_surface(std::vector<Point<3>>                    &vertices,
                      std::vector<std::array<unsigned int, 3>> &triangles,
                      const unsigned int                        axis,
                      const double                              position,
                      const bool                                keep_below)
  {
    CgalSurface mesh = to_cgal(vertices, triangles);
    // clip() keeps the negative side of the plane a x + b y + c z + d = 0.
    double n[3] = {0., 0., 0.};
    n[axis]     = keep_below ? 1. : -1.;
    const Kernel::Plane_3 plane(n[0], n[1], n[2], -n[axis] * position);
    CGAL::Polygon_mesh_processing::clip(mesh,
                                        plane,
                                        CGAL::parameters::clip_volume(true));
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
    mesh.collect_garbage();
    from_cgal(mesh, vertices, triangles);
  }
} // namespace sulcus
