#include <sulcus/base/input_error.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/geometry/mesh_import.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/geometry/tet_mesh.h>
#include <sulcus/geometry/tet_mesher.h>
#include <sulcus/surface/surface_checks.h>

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
    /** Where the imported brain scene declares these parameters. */
    const char *const section = "Scene/Mesh";

    std::string
    path(const std::string &entry)
    {
      return std::string(section) + "/" + entry;
    }

    /** @p text with $NAME and ${NAME} replaced by the environment's values. */
    std::string
    expand_variables(const std::string &text, const std::string &entry)
    {
      std::string out;
      for (std::size_t i = 0; i < text.size(); ++i)
      {
        if (text[i] != '$')
        {
          out += text[i];
          continue;
        }
        std::size_t begin = i + 1, end;
        if (begin < text.size() && text[begin] == '{')
        {
          end = text.find('}', begin);
          if (end == std::string::npos)
            throw InputError(entry, "unclosed ${ in '" + text + "'");
          ++begin;
          i = end;
        }
        else
        {
          end = begin;
          while (end < text.size()
                 && (std::isalnum(static_cast<unsigned char>(text[end]))
                     || text[end] == '_'))
            ++end;
          i = end - 1;
        }
        const std::string name  = text.substr(begin, end - begin);
        const char       *value = std::getenv(name.c_str());
        if (name.empty() || value == nullptr)
          throw InputError(entry,
                           "the environment variable '" + name + "' used in '"
                             + text + "' is not set");
        out += value;
      }
      return out;
    }

    std::string
    format(const double x, const int digits = 4)
    {
      std::ostringstream s;
      s.precision(digits);
      s << x;
      return s.str();
    }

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
              std::vector<std::string>   &report)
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
    fit_boundary_to_surface(ImportedMesh &mesh)
    {
      SurfaceDistance<3> surface;
      surface.reinit(mesh.surface);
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



  void
  MeshImportParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("File",
                      "",
                      Patterns::Anything(),
                      "A closed brain surface (.off, .ply, .stl, .obj, .vtk, "
                      ".vtu) that is filled with graded hexahedra, or a "
                      "tetrahedral volume mesh (.msh Gmsh 2.2 or 4.1, ASCII "
                      "or binary; .mesh Medit or Netgen neutral, .neu; .vtk "
                      "or .vtu with tetrahedra) that is split into "
                      "hexahedra. $NAME and ${NAME} are replaced by "
                      "environment variables, e.g. ${SULCUS_DATA_DIR}/"
                      "yin2025/Human_wk23_whole.off.");
    prm.declare_entry("Unit scale",
                      "1",
                      Patterns::Double(0.),
                      "Factor from the file's units to the units of the "
                      "model, applied before normalisation (e.g. 0.001 for "
                      "a file in mm when the model is in m).");
    prm.declare_entry("Centre",
                      "true",
                      Patterns::Bool(),
                      "Move the centre of the bounding box to the origin.");
    prm.declare_entry("Normalisation axis",
                      "x",
                      Patterns::Selection("x|y|z|none"),
                      "Divide all coordinates by L0 = L/2, L the extent "
                      "along this axis (the paper's choice is x, "
                      "left-right), so that the cortical thickness and the "
                      "cell sizes below are in units of L0; 'none' keeps "
                      "the scaled file units.");
    prm.declare_entry("Model",
                      "whole",
                      Patterns::Selection("whole|left half|right half"),
                      "'whole': the body the surface bounds. 'left half' / "
                      "'right half': only the part below / above the "
                      "symmetry plane (x < 0 is left in the RAS convention "
                      "of MRI), cut by that plane, which becomes a sliding "
                      "boundary (zero normal displacement): the symmetry "
                      "condition of one hemisphere, which also keeps it "
                      "from crossing the midline. Only for surfaces.");
    prm.declare_entry("Symmetry axis",
                      "x",
                      Patterns::Selection("x|y|z"),
                      "Normal of the symmetry plane of a half model.");
    prm.declare_entry("Symmetry plane position",
                      "0",
                      Patterns::Double(),
                      "Position of the symmetry plane along its axis, after "
                      "centring and normalisation.");
    prm.declare_entry("Repair non-manifold edges",
                      "false",
                      Patterns::Bool(),
                      "Drop the smallest extra faces at edges shared by more "
                      "than two faces instead of refusing the surface.");
    prm.declare_entry("Keep largest component",
                      "false",
                      Patterns::Bool(),
                      "If the surface has several large components, mesh "
                      "the largest instead of refusing the file.");
    prm.declare_entry("Minimum component fraction",
                      "0.05",
                      Patterns::Double(0., 1.),
                      "Components with fewer faces than this fraction of "
                      "the largest are floating fragments: dropped with a "
                      "warning.");
    prm.declare_entry("Surface cell size",
                      "0.1",
                      Patterns::Double(0.),
                      "Edge length of the tetrahedra at the surface (after "
                      "normalisation). Each tetrahedron becomes four "
                      "hexahedra of about half this size.");
    prm.declare_entry("Interior cell size",
                      "0.3",
                      Patterns::Double(0.),
                      "Largest tetrahedron edge, reached deep inside.");
    prm.declare_entry("Fine band depth",
                      "0.1",
                      Patterns::Double(0.),
                      "Depth under the surface that keeps the surface cell "
                      "size (a few cortical thicknesses).");
    prm.declare_entry("Size grading",
                      "0.5",
                      Patterns::Double(0.),
                      "Growth of the tetrahedron size per unit depth below "
                      "the fine band.");
    prm.declare_entry("Surface accuracy",
                      "0.1",
                      Patterns::Double(0.),
                      "Largest distance of the meshed surface from the input "
                      "surface, as a fraction of the surface cell size.");
  }



  void
  MeshImportParameters::parse_parameters(ParameterHandler &prm)
  {
    const std::string mesh_file = prm.get("File");
    if (mesh_file.empty())
      throw InputError(path("File"), "Scene/Type = mesh needs a mesh File");
    file                       = expand_variables(mesh_file, path("File"));
    unit_scale                 = prm.get_double("Unit scale");
    centre                     = prm.get_bool("Centre");
    const std::string axis     = prm.get("Normalisation axis");
    normalisation_axis         = axis == "none" ? -1 : axis[0] - 'x';
    const std::string name     = prm.get("Model");
    model                      = name == "left half"    ? Model::left_half
                                 : name == "right half" ? Model::right_half
                                                        : Model::whole;
    symmetry_axis              = prm.get("Symmetry axis")[0] - 'x';
    symmetry_position          = prm.get_double("Symmetry plane position");
    repair.repair_non_manifold = prm.get_bool("Repair non-manifold edges");
    repair.keep_largest_only   = prm.get_bool("Keep largest component");
    repair.min_component_fraction
      = prm.get_double("Minimum component fraction");
    surface_cell_size  = prm.get_double("Surface cell size");
    interior_cell_size = prm.get_double("Interior cell size");
    fine_band          = prm.get_double("Fine band depth");
    grading            = prm.get_double("Size grading");
    surface_accuracy   = prm.get_double("Surface accuracy");

    if (!(unit_scale > 0.))
      throw InputError(path("Unit scale"), "the unit scale must be positive");
    if (!(surface_cell_size > 0.))
      throw InputError(path("Surface cell size"),
                       "the surface cell size must be positive");
    if (interior_cell_size < surface_cell_size)
      throw InputError(path("Interior cell size"),
                       "the interior cell size (" + format(interior_cell_size)
                         + ") is smaller than the surface cell size ("
                         + format(surface_cell_size) + ")");
    if (!(surface_accuracy > 0.))
      throw InputError(path("Surface accuracy"),
                       "the surface accuracy must be positive");
    if (model != Model::whole && is_tet_mesh_file(file))
      throw InputError(path("Model"),
                       "a half model cuts a surface before meshing; '" + file
                         + "' is a volume mesh: use Model = whole");
  }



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
      normalise(tets.vertices, prm, report);
      result.surface = boundary_triangles(tets);
    }
    else
    {
      ClosedSurface surface = checked_surface(prm);
      report.insert(report.end(), surface.report.begin(), surface.report.end());
      normalise(surface.vertices, prm, report);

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
      tets = tetrahedralise(surface.vertices, surface.triangles, sizes);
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
    const auto        fit_start = Clock::now();
    const BoundaryFit fit       = fit_boundary_to_surface(result);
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
    return result;
  }



  ImportedMesh
  import_mesh(const MeshImportParameters &prm, const MPI_Comm comm)
  {
    const bool   root = Utilities::MPI::this_mpi_process(comm) == 0;
    ImportedMesh mesh;
    on_root(comm, [&]() { mesh = import_mesh(prm); });

    // Flat arrays: cheap to pack, no serialisation of deal.II types needed.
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
        cells.insert(cells.end(), c.vertices.begin(), c.vertices.end());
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
    for (std::size_t i = 0; i < cells.size(); i += 8)
    {
      CellData<3> c;
      std::copy(cells.begin() + i, cells.begin() + i + 8, c.vertices.begin());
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
