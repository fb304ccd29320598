#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/registration.h>
#include <sulcus/geometry/scenes/imported_brain_scene.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/geometry/surface_snap.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sulcus
{
  template <int dim>
  ImportedBrainScene<dim>::ImportedBrainScene() = default;



  template <int dim>
  ImportedBrainScene<dim>::~ImportedBrainScene() = default;



  template <int dim>
  void
  ImportedBrainScene<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Mesh");
    MeshImportParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::parse_parameters(ParameterHandler &prm)
  {
    if (dim != 3)
      throw InputError("Scene/Type",
                       "an imported brain is three-dimensional: set "
                       "Dimension = 3");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Mesh");
    try
    {
      import.parse_parameters(prm);
    }
    catch (...)
    {
      prm.leave_subsection();
      prm.leave_subsection();
      throw;
    }
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::create_coarse_mesh(
    parallel::distributed::Triangulation<dim> &tria)
  {
    if constexpr (dim == 3)
    {
      const ImportedMesh mesh = import_mesh(import, tria.get_communicator());
      report                  = mesh.report;
      file_to_mesh            = Placement<dim>();
      file_to_mesh.scale      = mesh.file_scale;
      file_to_mesh.shift      = mesh.file_shift;
      if (mesh.has_symmetry)
        plane = SymmetryPlane{mesh.symmetry_axis, mesh.symmetry_position};
      tria.create_triangulation(mesh.vertices, mesh.cells, SubCellData());
      measure_box(tria);

      // The outer surface is snapped onto the input surface after every
      // refinement (see SurfaceSnap); the cut face of a half brain is flat.
      const double tolerance = 1e-9 * half_extent.norm();
      const auto   on_plane  = [&](const auto &face)
      {
        if (!plane)
          return false;
        for (const unsigned int v : face->vertex_indices())
          if (std::abs(face->vertex(v)[plane->axis] - plane->position)
              > tolerance)
            return false;
        return true;
      };
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            cell->face(f)->set_boundary_id(on_plane(cell->face(f))
                                             ? BoundaryId::symmetry
                                             : BoundaryId::outer);
      auto surface = std::make_shared<SurfaceDistance<3>>();
      surface->reinit(mesh.surface);
      snapper = std::make_shared<SurfaceSnap>(surface,
                                              plane.has_value(),
                                              plane ? plane->axis : 0,
                                              plane ? plane->position : 0.);
    }
    (void)tria;
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::measure_box(const Triangulation<dim> &tria)
  {
    const auto &vertices = tria.get_vertices();
    Point<dim>  lo = vertices.front(), hi = lo;
    for (const auto &p : vertices)
      for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = std::min(lo[d], p[d]);
        hi[d] = std::max(hi[d], p[d]);
      }
    centre      = Point<dim>((lo + hi) / 2.);
    half_extent = (hi - lo) / 2.;
    supports.set_length_scale(length_scale());
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::place(
    parallel::distributed::Triangulation<dim> &tria,
    const Placement<dim>                      &placement)
  {
    if constexpr (dim == 3)
    {
      // Every rank holds the whole coarse mesh: each moves all of it.
      GridTools::transform([&](const Point<dim> &x) { return placement(x); },
                           tria);
      file_to_mesh.shift
        = placement.scale * (placement.rotation * file_to_mesh.shift)
          + placement.shift;
      file_to_mesh.rotation = placement.rotation * file_to_mesh.rotation;
      file_to_mesh.scale *= placement.scale;
      measure_box(tria);
      std::vector<std::array<Point<3>, 3>> moved
        = snapper->surface().simplices();
      for (auto &triangle : moved)
        for (auto &p : triangle)
          p = placement(p);
      auto surface = std::make_shared<SurfaceDistance<3>>();
      surface->reinit(moved);
      snapper = std::make_shared<SurfaceSnap>(surface,
                                              plane.has_value(),
                                              plane ? plane->axis : 0,
                                              plane ? plane->position : 0.);
    }
    (void)tria;
    (void)placement;
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::fit_to_surface(
    parallel::distributed::Triangulation<dim> &tria)
  {
    if constexpr (dim == 3)
      if (snapper)
      {
        const SnapStatistics s = snapper->snap(tria, BoundaryId::outer);
        std::ostringstream   line;
        line << "refined boundary: " << s.moved
             << " vertices moved onto the input surface, " << s.part_way
             << " part of the way and " << s.held
             << " held back to keep their cells valid (at most "
             << s.largest_held_distance << " off the surface)";
        report.push_back(line.str());
      }
    (void)tria;
  }



  namespace
  {
    /** Distances between the boundary and the input (see mesh_report()). */
    struct BoundaryFidelity
    {
      double   boundary_max = 0., boundary_mean = 0.;
      double   input_max = 0., input_mean = 0.;
      Point<3> boundary_worst, input_worst;
    };

    BoundaryFidelity
    boundary_fidelity(const Triangulation<3>   &tria,
                      const SurfaceDistance<3> &input,
                      const SurfaceDistance<3> &boundary)
    {
      BoundaryFidelity result;
      double           off = -1., off_sum = 0., n_off = 0.;
      // Boundary vertices of owned cells (shared ones counted per face: the
      // mean is over face corners).
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && cell->face(f)->boundary_id() == BoundaryId::outer)
              for (const unsigned int v : cell->face(f)->vertex_indices())
              {
                const Point<3> &p = cell->face(f)->vertex(v);
                const double    d = input.distance(p);
                if (d > off)
                {
                  off                   = d;
                  result.boundary_worst = p;
                }
                off_sum += d;
                n_off += 1.;
              }
      // The boundary is gathered on every rank: each computes the same.
      double missed = -1., missed_sum = 0., n_missed = 0.;
      for (const auto &t : input.simplices())
        for (const auto &p : t)
        {
          const double d = boundary.distance(p);
          if (d > missed)
          {
            missed             = d;
            result.input_worst = p;
          }
          missed_sum += d;
          n_missed += 1.;
        }
      if (const auto *p
          = dynamic_cast<const parallel::TriangulationBase<3> *>(&tria))
      {
        const MPI_Comm comm = p->get_communicator();
        // The farthest boundary vertex comes from the rank that has it.
        const auto largest    = Utilities::MPI::min_max_avg(off, comm);
        off                   = largest.max;
        result.boundary_worst = Utilities::MPI::broadcast(comm,
                                                          result.boundary_worst,
                                                          largest.max_index);
        off_sum               = Utilities::MPI::sum(off_sum, comm);
        n_off                 = Utilities::MPI::sum(n_off, comm);
      }
      result.boundary_max  = std::max(off, 0.);
      result.input_max     = std::max(missed, 0.);
      result.boundary_mean = n_off > 0. ? off_sum / n_off : 0.;
      result.input_mean    = n_missed > 0. ? missed_sum / n_missed : 0.;
      return result;
    }
  } // namespace



  template <int dim>
  std::vector<std::string>
  ImportedBrainScene<dim>::mesh_report(
    const Triangulation<dim>   &tria,
    const SurfaceDistance<dim> &boundary) const
  {
    std::vector<std::string> lines = report;
    if constexpr (dim == 3)
    {
      const auto fidelity
        = boundary_fidelity(tria, snapper->surface(), boundary);
      // Round-off (a flat face on its own input triangle) printed as 0.
      const auto print = [](const double x) { return x < 1e-12 ? 0. : x; };
      std::ostringstream line;
      line << "outer boundary at most " << print(fidelity.boundary_max)
           << " (mean " << print(fidelity.boundary_mean)
           << ") from the input surface, input surface at most "
           << print(fidelity.input_max) << " (mean "
           << print(fidelity.input_mean) << ") from the outer boundary";
      lines.push_back(line.str());
      if (fidelity.boundary_max > 1e-12 || fidelity.input_max > 1e-12)
      {
        std::ostringstream where;
        where << "farthest boundary vertex at " << fidelity.boundary_worst
              << ", farthest input vertex at " << fidelity.input_worst;
        lines.push_back(where.str());
      }
    }
    (void)tria;
    (void)boundary;
    return lines;
  }



  template <int dim>
  std::vector<std::string>
  ImportedBrainScene<dim>::validate_files(MPI_Comm comm) const
  {
    return check_mesh_file(import, comm);
  }



  template <int dim>
  std::string
  ImportedBrainScene<dim>::mesh_source() const
  {
    return import.file;
  }



  template <int dim>
  std::function<Point<dim>(const Point<dim> &)>
  ImportedBrainScene<dim>::from_input_file() const
  {
    return [frame = file_to_mesh](const Point<dim> &x) { return frame(x); };
  }



  template <int dim>
  void
  ImportedBrainScene<dim>::add_displacement_constraints(
    const DoFHandler<dim>     &dof_handler,
    AffineConstraints<double> &constraints)
  {
    Point<dim> origin = centre;
    if (plane)
    {
      const unsigned int a = plane->axis;
      const unsigned int b = (a + 1) % dim, c = (a + 2) % dim;
      origin[a] = plane->position;
      const FEValuesExtractors::Scalar normal(a);
      VectorTools::interpolate_boundary_values(
        dof_handler,
        BoundaryId::symmetry,
        Functions::ZeroFunction<dim>(dim),
        constraints,
        dof_handler.get_fe().component_mask(normal));
      Point<dim> beside = origin;
      beside[b] += 0.5 * half_extent[b];
      supports.fix(dof_handler, origin, {b, c}, constraints);
      supports.fix(dof_handler, beside, {c}, constraints);
      return;
    }
    Point<dim> along_x = origin, along_y = origin;
    along_x[0] += 0.5 * half_extent[0];
    along_y[1] += 0.5 * half_extent[1];
    supports.fix(dof_handler, origin, {0, 1, dim - 1}, constraints);
    supports.fix(dof_handler, along_x, {1, dim - 1}, constraints);
    supports.fix(dof_handler, along_y, {dim - 1}, constraints);
  }



  template <int dim>
  double
  ImportedBrainScene<dim>::length_scale() const
  {
    double largest = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      largest = std::max(largest, half_extent[d]);
    return largest;
  }



  template <int dim>
  std::optional<SymmetryPlane>
  ImportedBrainScene<dim>::symmetry_plane() const
  {
    return plane;
  }



  template class ImportedBrainScene<2>;
  template class ImportedBrainScene<3>;
} // namespace sulcus

SULCUS_REGISTER_SCENE(sulcus::ImportedBrainScene,
                      "mesh",
                      "a brain read from a surface or volume mesh file (3D; "
                      "subsection Mesh).")
