#include <sulcus/base/input_error.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/geometry/mesh_import.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/geometry/tet_mesh.h>
#include <sulcus/geometry/tet_mesher.h>
#include <sulcus/surface/surface_checks.h>
#include <sulcus/surface/surface_smoothing.h>

#include "mesh_import_tools.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace sulcus
{
  namespace
  {
    using namespace mesh_import_tools;


    /** Bounding box of @p points. */
    std::pair<Point<3>, Point<3>>
    bounding_box(const std::vector<Point<3>> &points)
    {
      Point<3> lo = points.front(), hi = points.front();
      for (const auto &p : points)
        for (unsigned int d = 0; d < 3; ++d)
        {
          lo[d] = std::min(lo[d], p[d]);
          hi[d] = std::max(hi[d], p[d]);
        }
      return {lo, hi};
    }

    /**
     * Scale by the unit factor, centre on the bounding box and divide by
     * the half extent along the normalisation axis (reported: the length
     * that became 1).
     */
    void
    normalise(std::vector<Point<3>>      &points,
              const MeshImportParameters &prm,
              std::vector<std::string>   &report,
              ImportedMesh               &result)
    {
      for (auto &p : points)
        p *= prm.unit_scale;
      const auto [lo, hi] = bounding_box(points);
      const Point<3> centre((lo + hi) / 2.);
      double         length = 1.;
      if (prm.normalisation_axis >= 0)
        length = (hi[prm.normalisation_axis] - lo[prm.normalisation_axis]) / 2.;
      for (auto &p : points)
      {
        if (prm.centre)
          p = Point<3>(p - centre);
        p /= length;
      }
      result.file_scale = prm.unit_scale / length;
      result.file_shift
        = prm.centre ? Tensor<1, 3>(-centre / length) : Tensor<1, 3>();
      report.push_back("extent " + format(hi[0] - lo[0]) + " x "
                       + format(hi[1] - lo[1]) + " x " + format(hi[2] - lo[2])
                       + (prm.centre ? ", centred" : "") + ", length unit "
                       + format(length, 6));
    }

    /**
     * The faces that occur once among the tetrahedra's faces, turned so that
     * their normal points away from the tetrahedron they bound.
     */
    std::vector<std::array<Point<3>, 3>>
    boundary_triangles(const TetMesh &mesh)
    {
      std::map<std::array<unsigned int, 3>, std::array<unsigned int, 4>> seen;
      for (const auto &t : mesh.tetrahedra)
        for (unsigned int k = 0; k < 4; ++k)
        {
          std::array<unsigned int, 3> key{
            {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]}};
          std::sort(key.begin(), key.end());
          const auto it = seen.find(key);
          if (it != seen.end())
            seen.erase(it);
          else
            seen[key]
              = {{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4], t[k]}};
        }
      std::vector<std::array<Point<3>, 3>> result;
      for (const auto &[key, f] : seen)
      {
        std::array<Point<3>, 3> tri{
          {mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]}};
        if (cross_product_3d(tri[1] - tri[0], tri[2] - tri[0])
              * (mesh.vertices[f[3]] - tri[0])
            > 0.)
          std::swap(tri[1], tri[2]);
        result.push_back(tri);
      }
      return result;
    }

    /** Whether all corners of @p t lie on the plane x_axis = position. */
    bool
    on_plane(const std::array<Point<3>, 3> &t,
             const unsigned int             axis,
             const double                   position,
             const double                   tolerance)
    {
      for (const auto &p : t)
        if (std::abs(p[axis] - position) > tolerance)
          return false;
      return true;
    }

    /**
     * Run @p f on rank 0 of @p comm only. An InputError it throws is
     * broadcast and thrown on every rank, so that no rank waits for a
     * result that will not come.
     */
    template <typename Function>
    void
    on_root(const MPI_Comm comm, Function &&f)
    {
      // (entry path, file, line, message); an empty message: no error.
      std::tuple<std::string, std::string, unsigned int, std::string> error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        try
        {
          f();
        }
        catch (const InputError &e)
        {
          error = {e.entry_path(), e.file(), e.line(), e.message()};
        }
      error = Utilities::MPI::broadcast(comm, error, 0);
      const auto &[entry, file, line, message] = error;
      if (message.empty())
        return;
      if (!entry.empty())
        throw InputError(entry, message);
      throw InputError(file, line, message);
    }

    /** Read the surface file and check it (see check_closed_surface()). */
    ClosedSurface
    checked_surface(const MeshImportParameters &prm)
    {
      const SurfaceMesh    input   = read_surface(prm.file);
      SurfaceRepairOptions options = prm.repair;
      options.repair_hint = "set 'Repair non-manifold edges = true' in "
                            "subsection Scene/Mesh to drop the extra faces";
      options.keep_hint   = "set 'Keep largest component = true' in subsection "
                            "Scene/Mesh to mesh the largest";
      ClosedSurface surface = check_closed_surface(input, prm.file, options);
      surface.report.insert(surface.report.begin(),
                            "read " + std::to_string(input.vertices.size())
                              + " vertices, "
                              + std::to_string(input.triangles.size())
                              + " triangles");
      surface.report.push_back(
        "closed, manifold, oriented outwards, no self-intersection: "
        + std::to_string(surface.vertices.size()) + " vertices, "
        + std::to_string(surface.triangles.size()) + " triangles, genus "
        + std::to_string(surface.genus));
      return surface;
    }

    /**
     * Taubin-smooth the checked and normalised input surface by @p passes
     * and report how far its vertices moved: the mesh is then built on,
     * fitted and snapped to the smoothed surface, as if it had been read.
     */
    void
    smooth_input(ClosedSurface            &surface,
                 const unsigned int        passes,
                 std::vector<std::string> &report)
    {
      if (passes == 0)
        return;
      const std::vector<Point<3>> before = surface.vertices;
      smooth_vertices(surface.vertices,
                      surface.triangles,
                      passes,
                      Smoothing::taubin);
      double largest = 0., sum = 0.;
      for (std::size_t v = 0; v < before.size(); ++v)
      {
        const double moved = surface.vertices[v].distance(before[v]);
        largest            = std::max(largest, moved);
        sum += moved;
      }
      std::ostringstream s;
      s << "surface smoothing: " << passes
        << " Taubin passes moved the vertices by at most " << largest
        << " (mean " << sum / std::max<std::size_t>(before.size(), 1) << ")";
      report.push_back(s.str());
    }



    /** What fit_boundary_to_surface() did. */
    struct BoundaryFit
    {
      double       largest_move          = 0.;
      unsigned int held                  = 0;
      unsigned int rounds                = 0;
      double       worst_scaled_jacobian = 0.;
    };

    /**
     * Move the vertices of the hexahedra's boundary faces onto the input
     * surface (the split put the new ones on the tetrahedra's flat faces):
     * the coarse mesh then starts on the brain surface, as its refinements
     * will be. Vertices on the symmetry plane of a half brain stay. A move
     * is kept only if the cells around the vertex stay as good as a quarter
     * of what they were (and valid): where the closest point is across a
     * narrow gap that the tetrahedra bridged, the vertex stays. Such a
     * vertex may move once the interior vertices have been smoothed away
     * from it, so projection and smoothing alternate (at most four rounds)
     * while fewer vertices are held.
     */
    BoundaryFit
    fit_boundary_to_surface(ImportedMesh             &mesh,
                            const SurfaceDistance<3> &surface)
    {
      const auto on_boundary
        = boundary_vertices(mesh.cells, mesh.vertices.size());
      const auto around = cells_at_vertices(mesh.cells, mesh.vertices.size());
      const auto worst_corner = [&](const unsigned int v)
      { return worst_scaled_jacobian(around[v], mesh.cells, mesh.vertices); };

      BoundaryFit fit;
      for (bool gained = true; gained && fit.rounds < 4;)
      {
        unsigned int held = 0;
        for (unsigned int v = 0; v < mesh.vertices.size(); ++v)
          if (on_boundary[v]
              && !(mesh.has_symmetry
                   && std::abs(mesh.vertices[v][mesh.symmetry_axis]
                               - mesh.symmetry_position)
                        < 1e-9))
          {
            const Point<3> old    = mesh.vertices[v];
            const Point<3> target = surface.closest_point(old);
            const double   before = worst_corner(v);
            mesh.vertices[v]      = target;
            if (worst_corner(v) < std::min(0.25 * before, 0.05))
            {
              mesh.vertices[v] = old;
              held += old.distance(target) > 1e-12;
            }
            else
              fit.largest_move
                = std::max(fit.largest_move, old.distance(target));
          }
        fit.worst_scaled_jacobian
          = smooth_hexahedra(mesh.vertices, mesh.cells, 10);
        gained   = held > 0 && (fit.rounds == 0 || held < fit.held);
        fit.held = held;
        ++fit.rounds;
      }
      return fit;
    }
  } // namespace



  ImportedMesh
  import_mesh(const MeshImportParameters &prm)
  {
    ImportedMesh result;
    auto        &report = result.report;
    auto         start  = Clock::now();
    TetMesh      tets;

    if (is_tet_mesh_file(prm.file))
    {
      tets = read_tet_mesh(prm.file);
      report.push_back("read " + std::to_string(tets.vertices.size())
                       + " vertices, " + std::to_string(tets.tetrahedra.size())
                       + " tetrahedra");
      if (orient_tetrahedra(tets, prm.file))
        report.push_back("all tetrahedra were negatively oriented: flipped");
      normalise(tets.vertices, prm, report, result);
      result.surface = boundary_triangles(tets);
    }
    else
    {
      ClosedSurface surface = checked_surface(prm);
      report.insert(report.end(), surface.report.begin(), surface.report.end());
      normalise(surface.vertices, prm, report, result);
      smooth_input(surface, prm.smoothing_passes, report);

      TetMesherSizes sizes;
      sizes.surface                   = prm.surface_cell_size;
      sizes.interior                  = prm.interior_cell_size;
      sizes.fine_band                 = prm.fine_band;
      sizes.grading                   = prm.grading;
      sizes.surface_distance_fraction = prm.surface_accuracy;
      if (prm.model != MeshImportParameters::Model::whole)
      {
        const bool below = prm.model == MeshImportParameters::Model::left_half;
        const auto [lo, hi] = bounding_box(surface.vertices);
        if (!(lo[prm.symmetry_axis] < prm.symmetry_position
              && prm.symmetry_position < hi[prm.symmetry_axis]))
          throw InputError(path("Symmetry plane position"),
                           "the plane at " + format(prm.symmetry_position)
                             + " does not cut the surface (it spans "
                             + format(lo[prm.symmetry_axis]) + " to "
                             + format(hi[prm.symmetry_axis]) + ")");
        clip_closed_surface(surface.vertices,
                            surface.triangles,
                            prm.symmetry_axis,
                            prm.symmetry_position,
                            below);
        result.has_symmetry      = true;
        result.symmetry_axis     = prm.symmetry_axis;
        result.symmetry_position = prm.symmetry_position;
        // The cut edge is a sharp feature that the mesh must keep.
        sizes.feature_angle = 60.;
        report.push_back(std::string("kept the ") + (below ? "left" : "right")
                         + " half: " + std::to_string(surface.triangles.size())
                         + " triangles with the cut face");
      }
      const double read_seconds = seconds_since(start);
      start                     = Clock::now();
      try
      {
        tets = tetrahedralise(surface.vertices, surface.triangles, sizes);
      }
      catch (const MesherFailure &e)
      {
        throw InputError(
          prm.file,
          0,
          "the tetrahedral mesher (CGAL Mesh_3) gave up on this surface: "
            + std::string(e.what())
            + "; a slightly different 'Surface cell size' or 'Symmetry "
              "plane position' moves its points off such a spot");
      }
      orient_tetrahedra(tets, prm.file);
      report.push_back("timing: read and checked in " + format(read_seconds, 3)
                       + " s, tetrahedralised in "
                       + format(seconds_since(start), 3) + " s");
      for (const auto &t : surface.triangles)
      {
        const std::array<Point<3>, 3> tri{{surface.vertices[t[0]],
                                           surface.vertices[t[1]],
                                           surface.vertices[t[2]]}};
        if (!result.has_symmetry
            || !on_plane(
              tri, result.symmetry_axis, result.symmetry_position, 1e-9))
          result.surface.push_back(tri);
      }
    }

    if (prm.layers.enabled)
    {
      const auto [n, removed] = remove_boundary_caps(tets);
      report.push_back(std::to_string(n)
                       + " tetrahedra with two or more boundary faces removed "
                         "for the cortex layers (volume "
                       + format(removed, 3) + ")");
    }
    if (const unsigned int n = remove_pinched_tetrahedra(tets))
      report.push_back(std::to_string(n)
                       + " tetrahedra removed where parts of the mesh touched "
                         "only along an edge or at a vertex");
    report.push_back(std::to_string(tets.vertices.size()) + " vertices, "
                     + std::to_string(tets.tetrahedra.size())
                     + " tetrahedra, volume " + format(volume(tets), 6));
    split_into_hexahedra(tets, result.vertices, result.cells);
    report.push_back("split into " + std::to_string(result.cells.size())
                     + " hexahedra with "
                     + std::to_string(result.vertices.size()) + " vertices");
    const auto         fit_start = Clock::now();
    SurfaceDistance<3> surface;
    surface.reinit(result.surface);
    const BoundaryFit fit = fit_boundary_to_surface(result, surface);
    report.push_back(
      "boundary edge midpoints and face centres moved onto the input "
      "surface, by at most "
      + format(fit.largest_move < 1e-12 ? 0. : fit.largest_move, 3) + " ("
      + std::to_string(fit.held) + " held back to keep their cells valid)");
    report.push_back("interior vertices smoothed: smallest scaled Jacobian "
                     + format(fit.worst_scaled_jacobian, 3));
    report.push_back("timing: boundary fit (" + std::to_string(fit.rounds)
                     + " rounds of projection and smoothing) in "
                     + format(seconds_since(fit_start), 3) + " s");
    if (prm.layers.enabled)
    {
      const auto                layer_start = Clock::now();
      std::optional<LayerPlane> plane;
      if (result.has_symmetry)
        plane = LayerPlane{result.symmetry_axis, result.symmetry_position};
      const CortexLayerReport layers = insert_cortex_layers(
        result.vertices, result.cells, surface, prm.layers, plane);
      for (const auto &line : layers.lines(prm.layers))
        report.push_back(line);
      report.push_back("timing: cortex layers in "
                       + format(seconds_since(layer_start), 3) + " s");
    }
    return result;
  }



  ImportedMesh
  import_mesh(const MeshImportParameters &prm, const MPI_Comm comm)
  {
    const bool   root = Utilities::MPI::this_mpi_process(comm) == 0;
    ImportedMesh mesh;
    on_root(comm, [&]() { mesh = import_mesh(prm); });

    // Flat arrays: cheap to pack, no serialisation of deal.II types needed;
    // a cell is its eight vertices and its material id.
    std::vector<double>       coordinates, surface;
    std::vector<unsigned int> cells;
    if (root)
    {
      for (const auto &p : mesh.vertices)
        coordinates.insert(coordinates.end(), {p[0], p[1], p[2]});
      for (const auto &t : mesh.surface)
        for (const auto &p : t)
          surface.insert(surface.end(), {p[0], p[1], p[2]});
      for (const auto &c : mesh.cells)
      {
        cells.insert(cells.end(), c.vertices.begin(), c.vertices.end());
        cells.push_back(c.material_id);
      }
    }
    coordinates = Utilities::MPI::broadcast(comm, coordinates, 0);
    surface     = Utilities::MPI::broadcast(comm, surface, 0);
    cells       = Utilities::MPI::broadcast(comm, cells, 0);
    mesh.report = Utilities::MPI::broadcast(comm, mesh.report, 0);
    const auto plane
      = Utilities::MPI::broadcast(comm,
                                  std::make_tuple(mesh.has_symmetry,
                                                  mesh.symmetry_axis,
                                                  mesh.symmetry_position),
                                  0);
    std::tie(mesh.has_symmetry, mesh.symmetry_axis, mesh.symmetry_position)
      = plane;
    const auto frame
      = Utilities::MPI::broadcast(comm,
                                  std::array<double, 4>{{mesh.file_scale,
                                                         mesh.file_shift[0],
                                                         mesh.file_shift[1],
                                                         mesh.file_shift[2]}},
                                  0);
    mesh.file_scale = frame[0];
    for (unsigned int d = 0; d < 3; ++d)
      mesh.file_shift[d] = frame[d + 1];
    if (root)
      return mesh;

    for (std::size_t i = 0; i < coordinates.size(); i += 3)
      mesh.vertices.emplace_back(coordinates[i],
                                 coordinates[i + 1],
                                 coordinates[i + 2]);
    for (std::size_t i = 0; i < surface.size(); i += 9)
      mesh.surface.push_back(
        {{Point<3>(surface[i], surface[i + 1], surface[i + 2]),
          Point<3>(surface[i + 3], surface[i + 4], surface[i + 5]),
          Point<3>(surface[i + 6], surface[i + 7], surface[i + 8])}});
    for (std::size_t i = 0; i < cells.size(); i += 9)
    {
      CellData<3> c;
      std::copy(cells.begin() + i, cells.begin() + i + 8, c.vertices.begin());
      c.material_id = cells[i + 8];
      mesh.cells.push_back(c);
    }
    return mesh;
  }



  std::vector<std::string>
  check_mesh_file(const MeshImportParameters &prm, const MPI_Comm comm)
  {
    std::vector<std::string> report;
    on_root(comm,
            [&]()
            {
              if (is_tet_mesh_file(prm.file))
              {
                TetMesh tets = read_tet_mesh(prm.file);
                orient_tetrahedra(tets, prm.file);
                report.push_back(std::to_string(tets.tetrahedra.size())
                                 + " tetrahedra, valid");
              }
              else
                report = checked_surface(prm).report;
            });
    return Utilities::MPI::broadcast(comm, report, 0);
  }
} // namespace sulcus
