#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/ellipsoid_manifold.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/geometry/surface_snap.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sulcus
{
  void
  SceneParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.declare_entry("Type",
                      "ellipsoid",
                      Patterns::Selection("ellipsoid|layer|box|mesh"),
                      "'mesh': a brain read from 'Mesh file' (3D; see "
                      "subsection Mesh import). "
                      "'ellipsoid': a free ellipse (2D, plane strain) or "
                      "ellipsoid (3D); a disk or ball if the semi-axes are "
                      "equal. 'layer': a growing film on a substrate block, "
                      "clamped at the bottom. 'box': the unit square or "
                      "cube, for the method of manufactured solutions only "
                      "(its whole boundary takes the manufactured "
                      "displacement).");
    prm.declare_entry("Mesh file",
                      "",
                      Patterns::Anything(),
                      "For Type = mesh: a closed brain surface (.off, .ply, "
                      ".stl, .obj, .vtk, .vtu) that is filled with graded "
                      "hexahedra, or a tetrahedral volume mesh (.msh Gmsh "
                      "2.2 or 4.1, ASCII or binary; .mesh Medit or Netgen "
                      "neutral, .neu; .vtk or .vtu with tetrahedra) that is "
                      "split into hexahedra. "
                      "$NAME and ${NAME} are replaced by environment "
                      "variables, e.g. ${SULCUS_DATA_DIR}/yin2025/"
                      "Human_wk23_whole.off.");
    prm.declare_entry("Semi-axes",
                      "1, 1",
                      Patterns::List(Patterns::Double(0.), 2, 3),
                      "Semi-axes of the ellipsoid, one per dimension.");
    prm.declare_entry("Layer width",
                      "1",
                      Patterns::Double(0.),
                      "Lateral size W of the layer block (its period if the "
                      "sides are periodic).");
    prm.declare_entry("Layer depth",
                      "0.5",
                      Patterns::Double(0.),
                      "Depth D of the layer block (film plus substrate).");
    prm.declare_entry("Lateral boundary",
                      "periodic",
                      Patterns::Selection("periodic|sliding"),
                      "Lateral sides of the layer block: periodic, or "
                      "sliding (zero normal displacement, free tangential "
                      "motion). Free (traction-free) sides would let the "
                      "film expand without compression, so they are not "
                      "offered.");
    prm.leave_subsection();
    MeshImportParameters::declare_parameters(prm);

    prm.enter_subsection("Mesh refinement");
    prm.declare_entry("Global refinements",
                      "3",
                      Patterns::Integer(0, 12),
                      "Uniform refinements of the coarse mesh.");
    prm.declare_entry("Cortex refinements",
                      "2",
                      Patterns::Integer(0, 12),
                      "Further refinements of the cells near the outer "
                      "surface, after the uniform ones.");
    prm.declare_entry("Cortex refinement depth",
                      "2",
                      Patterns::Double(0.),
                      "Cells closer to the outer surface than this many "
                      "initial thicknesses h(0) (plus their diameter) are "
                      "refined by the cortex refinements.");
    prm.leave_subsection();
  }



  void
  SceneParameters::parse_parameters(ParameterHandler  &prm,
                                    const unsigned int dim)
  {
    prm.enter_subsection("Scene");
    const std::string name      = prm.get("Type");
    type                        = name == "layer"  ? Type::layer
                                  : name == "box"  ? Type::box
                                  : name == "mesh" ? Type::mesh
                                                   : Type::ellipsoid;
    const std::string mesh_file = prm.get("Mesh file");
    semi_axes                   = Utilities::string_to_double(
      Utilities::split_string_list(prm.get("Semi-axes")));
    layer_width = prm.get_double("Layer width");
    layer_depth = prm.get_double("Layer depth");
    lateral     = prm.get("Lateral boundary") == "sliding" ? Lateral::sliding
                                                           : Lateral::periodic;
    prm.leave_subsection();

    if (type == Type::mesh)
    {
      if (dim != 3)
        throw InputError("Scene/Type",
                         "an imported brain is three-dimensional: set "
                         "Dimension = 3");
      if (mesh_file.empty())
        throw InputError("Scene/Mesh file", "Type = mesh needs a Mesh file");
      import.parse_parameters(prm, mesh_file);
    }
    if (type == Type::ellipsoid && semi_axes.size() != dim)
      throw InputError("Scene/Semi-axes",
                       std::to_string(semi_axes.size())
                         + " semi-axes given, but Dimension = "
                         + std::to_string(dim) + " needs "
                         + std::to_string(dim));
    for (const double a : semi_axes)
      if (!(a > 0.))
        throw InputError("Scene/Semi-axes", "semi-axes must be positive");
    if (type == Type::layer && !(layer_width > 0. && layer_depth > 0.))
      throw InputError("Scene/Layer depth",
                       "the layer block needs a positive width and depth");

    prm.enter_subsection("Mesh refinement");
    global_refinements  = prm.get_integer("Global refinements");
    cortex_refinements  = prm.get_integer("Cortex refinements");
    cortex_depth_factor = prm.get_double("Cortex refinement depth");
    prm.leave_subsection();
    if (type == Type::ellipsoid && global_refinements == 0)
      throw InputError("Mesh refinement/Global refinements",
                       "the ellipsoid needs at least 1 global refinement "
                       "(its centre becomes a mesh vertex, where the "
                       "rigid-body constraint sits)");
  }



  template <int dim>
  Scene<dim>::Scene(const SceneParameters &parameters)
      : prm(parameters)
  {
  }



  template <int dim>
  void
  Scene<dim>::create_coarse_mesh(
    parallel::distributed::Triangulation<dim> &tria) const
  {
    if (prm.type == SceneParameters::Type::box)
    {
      // All of the boundary is the outer surface and carries the
      // manufactured displacement.
      GridGenerator::hyper_cube(tria, 0., 1.);
      return;
    }
    if (prm.type == SceneParameters::Type::mesh)
    {
      create_imported_mesh(tria);
      return;
    }
    if (prm.type == SceneParameters::Type::ellipsoid)
    {
      Tensor<1, dim> axes;
      for (unsigned int d = 0; d < dim; ++d)
        axes[d] = prm.semi_axes[d];
      GridGenerator::hyper_ball(tria, Point<dim>(), 1.);
      tria.reset_all_manifolds();
      GridTools::transform(
        [&axes](const Point<dim> &p)
        {
          Point<dim> q;
          for (unsigned int d = 0; d < dim; ++d)
            q[d] = p[d] * axes[d];
          return q;
        },
        tria);
      tria.set_all_manifold_ids(1);
      tria.set_all_manifold_ids_on_boundary(0);
      tria.set_manifold(0, EllipsoidManifold<dim>(axes));
      TransfiniteInterpolationManifold<dim> interior;
      interior.initialize(tria);
      tria.set_manifold(1, interior);
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            cell->face(f)->set_boundary_id(BoundaryId::outer);
    }
    else
    {
      // Cells of aspect ratio close to 1: as many across the width as
      // the width holds depths.
      std::vector<unsigned int> reps(dim, 1);
      Point<dim>                lo, hi;
      for (unsigned int d = 0; d + 1 < dim; ++d)
      {
        reps[d] = std::max(1u,
                           static_cast<unsigned int>(
                             std::round(prm.layer_width / prm.layer_depth)));
        lo[d]   = -prm.layer_width / 2.;
        hi[d]   = prm.layer_width / 2.;
      }
      lo[dim - 1] = -prm.layer_depth;
      hi[dim - 1] = 0.;
      GridGenerator::subdivided_hyper_rectangle(tria, reps, lo, hi, true);
      // colorize: x- 0, x+ 1, y- 2, y+ 3, z- 4, z+ 5.
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
          {
            const unsigned int id = cell->face(f)->boundary_id();
            if (id == 2 * (dim - 1) + 1)
              cell->face(f)->set_boundary_id(BoundaryId::outer);
            else if (id == 2 * (dim - 1))
              cell->face(f)->set_boundary_id(BoundaryId::bottom);
            else
              cell->face(f)->set_boundary_id(BoundaryId::side_first + id);
          }
      if (prm.lateral == SceneParameters::Lateral::periodic)
      {
        std::vector<GridTools::PeriodicFacePair<
          typename parallel::distributed::Triangulation<dim>::cell_iterator>>
          pairs;
        for (unsigned int d = 0; d + 1 < dim; ++d)
          GridTools::collect_periodic_faces(tria,
                                            BoundaryId::side_first + 2 * d,
                                            BoundaryId::side_first + 2 * d + 1,
                                            d,
                                            pairs);
        tria.add_periodicity(pairs);
      }
    }
  }



  template <int dim>
  void
  Scene<dim>::create_imported_mesh(
    parallel::distributed::Triangulation<dim> &tria) const
  {
    if constexpr (dim == 3)
    {
      const ImportedMesh mesh
        = import_mesh(prm.import, tria.get_communicator());
      report            = mesh.report;
      has_symmetry      = mesh.has_symmetry;
      symmetry_axis     = mesh.symmetry_axis;
      symmetry_position = mesh.symmetry_position;
      tria.create_triangulation(mesh.vertices, mesh.cells, SubCellData());

      Point<dim> lo = mesh.vertices.front(), hi = lo;
      for (const auto &p : mesh.vertices)
        for (unsigned int d = 0; d < dim; ++d)
        {
          lo[d] = std::min(lo[d], p[d]);
          hi[d] = std::max(hi[d], p[d]);
        }
      imported_centre      = Point<dim>((lo + hi) / 2.);
      imported_half_extent = (hi - lo) / 2.;

      // The outer surface is snapped onto the input surface after every
      // refinement (see SurfaceSnap); the cut face of a half brain is flat.
      const double tolerance = 1e-9 * imported_half_extent.norm();
      const auto   on_plane  = [&](const auto &face)
      {
        if (!has_symmetry)
          return false;
        for (const unsigned int v : face->vertex_indices())
          if (std::abs(face->vertex(v)[symmetry_axis] - symmetry_position)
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
                                              has_symmetry,
                                              symmetry_axis,
                                              symmetry_position);
    }
    else
    {
      (void)tria;
      Assert(false, ExcInternalError());
    }
  }



  template <int dim>
  void
  Scene<dim>::refine_initial_mesh(
    parallel::distributed::Triangulation<dim> &tria,
    const CorticalProfile                     &profile) const
  {
    for (unsigned int r = 0; r < prm.global_refinements; ++r)
    {
      tria.refine_global(1);
      fit_to_surface(tria);
    }
    const double depth = prm.cortex_depth_factor * profile.thickness(0.);
    for (unsigned int r = 0; r < prm.cortex_refinements; ++r)
    {
      SurfaceDistance<dim> distance;
      distance.reinit(tria, outer_surface_ids());
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned()
            && distance.distance(cell->center()) < depth + cell->diameter())
          cell->set_refine_flag();
      tria.execute_coarsening_and_refinement();
      fit_to_surface(tria);
    }
  }



  template <int dim>
  void
  Scene<dim>::fit_to_surface(
    parallel::distributed::Triangulation<dim> &tria) const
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



  template <int dim>
  BoundaryFidelity
  Scene<dim>::distance_to_input(const Triangulation<dim>   &tria,
                                const SurfaceDistance<dim> &boundary) const
  {
    BoundaryFidelity result;
    if constexpr (dim == 3)
      if (snapper)
      {
        double off = -1., off_sum = 0., n_off = 0.;
        // Boundary vertices of owned cells (shared ones counted per face:
        // the mean is over face corners).
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary()
                  && cell->face(f)->boundary_id() == BoundaryId::outer)
                for (const unsigned int v : cell->face(f)->vertex_indices())
                {
                  const Point<3> &p = cell->face(f)->vertex(v);
                  const double    d = snapper->surface().distance(p);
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
        for (const auto &t : snapper->surface().simplices())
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
            = dynamic_cast<const parallel::TriangulationBase<dim> *>(&tria))
        {
          const MPI_Comm comm = p->get_communicator();
          // The farthest boundary vertex comes from the rank that has it.
          const auto largest = Utilities::MPI::min_max_avg(off, comm);
          off                = largest.max;
          result.boundary_worst
            = Utilities::MPI::broadcast(comm,
                                        result.boundary_worst,
                                        largest.max_index);
          off_sum = Utilities::MPI::sum(off_sum, comm);
          n_off   = Utilities::MPI::sum(n_off, comm);
        }
        result.boundary_max  = std::max(off, 0.);
        result.input_max     = std::max(missed, 0.);
        result.boundary_mean = n_off > 0. ? off_sum / n_off : 0.;
        result.input_mean    = n_missed > 0. ? missed_sum / n_missed : 0.;
      }
    (void)tria;
    (void)boundary;
    return result;
  }



  template <int dim>
  std::set<types::boundary_id>
  Scene<dim>::outer_surface_ids() const
  {
    return {BoundaryId::outer};
  }



  namespace
  {
    /**
     * The mesh vertex closest to @p target, the same on every rank: each
     * rank proposes its closest locally owned vertex, the closest wins (ties
     * go to the lowest rank, whose point is then broadcast).
     */
    template <int dim>
    Point<dim>
    nearest_vertex(const DoFHandler<dim> &dof_handler, const Point<dim> &target)
    {
      double     best = std::numeric_limits<double>::max();
      Point<dim> best_point;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            if (cell->vertex(v).distance(target) < best)
            {
              best       = cell->vertex(v).distance(target);
              best_point = cell->vertex(v);
            }
      const MPI_Comm comm = dof_handler.get_communicator();
      const auto     all  = Utilities::MPI::all_gather(comm, best);
      unsigned int   root = 0;
      for (unsigned int r = 1; r < all.size(); ++r)
        if (all[r] < all[root])
          root = r;
      return Utilities::MPI::broadcast(comm, best_point, root);
    }

    /** Constrain the listed components of the dofs at vertex @p p to 0. */
    template <int dim>
    void
    fix_vertex(const DoFHandler<dim>           &dof_handler,
               const Point<dim>                &p,
               const std::vector<unsigned int> &components,
               const double                     tolerance,
               AffineConstraints<double>       &constraints)
    {
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int v : cell->vertex_indices())
            if (cell->vertex(v).distance(p) < tolerance)
              for (const unsigned int c : components)
              {
                const auto dof = cell->vertex_dof_index(v, c);
                if (!constraints.is_constrained(dof))
                  constraints.add_line(dof);
              }
    }
  } // namespace



  template <int dim>
  Point<dim>
  Scene<dim>::pinned_vertex(const DoFHandler<dim> &dof_handler,
                            const Point<dim>      &target) const
  {
    // The vertex chosen first is kept while it exists, so that adaptive
    // refinement (which may create a vertex nearer to the target) does not
    // move a point constraint onto a vertex that has already moved.
    const double tolerance = 1e-12 * length_scale();
    auto         pin       = std::find_if(pins.begin(),
                            pins.end(),
                            [&](const auto &p)
                            { return p.first.distance(target) <= tolerance; });
    if (pin == pins.end())
      pin = pins.insert(pins.end(),
                        {target, nearest_vertex(dof_handler, target)});
    else if (nearest_vertex(dof_handler, pin->second).distance(pin->second)
             > tolerance)
      pin->second = nearest_vertex(dof_handler, target);
    return pin->second;
  }



  template <int dim>
  void
  Scene<dim>::add_displacement_constraints(
    const DoFHandler<dim>     &dof_handler,
    AffineConstraints<double> &constraints) const
  {
    if (prm.type == SceneParameters::Type::ellipsoid)
    {
      const double tol = 1e-10 * length_scale();
      Point<dim>   b, c;
      b[0] = 0.5 * prm.semi_axes[0];
      c[1] = 0.5 * prm.semi_axes[1];
      fix_vertex(dof_handler,
                 pinned_vertex(dof_handler, Point<dim>()),
                 dim == 2 ? std::vector<unsigned int>{0, 1}
                          : std::vector<unsigned int>{0, 1, 2},
                 tol,
                 constraints);
      fix_vertex(dof_handler,
                 pinned_vertex(dof_handler, b),
                 dim == 2 ? std::vector<unsigned int>{1}
                          : std::vector<unsigned int>{1, 2},
                 tol,
                 constraints);
      if (dim == 3)
        fix_vertex(dof_handler,
                   pinned_vertex(dof_handler, c),
                   {dim - 1},
                   tol,
                   constraints);
      return;
    }

    if (prm.type == SceneParameters::Type::box)
      return; // Dirichlet data come from the manufactured solution.

    if (prm.type == SceneParameters::Type::mesh)
    {
      // A free body: the same statically determinate point constraints as
      // the ellipsoid, at the mesh vertices nearest to the centre and to
      // points half a semi-extent away along x and y. A half brain slides
      // on its cut face instead (the normal component is zero there), which
      // leaves the two in-plane translations and the rotation about the
      // normal, removed at the vertices nearest to the face's centre and
      // to a point beside it.
      const double   tol = 1e-10 * length_scale();
      const unsigned a   = symmetry_axis;
      const unsigned b = (a + 1) % dim, c = (a + 2) % dim;
      Point<dim>     origin = imported_centre;
      if (has_symmetry)
      {
        origin[a] = symmetry_position;
        const FEValuesExtractors::Scalar normal(a);
        VectorTools::interpolate_boundary_values(
          dof_handler,
          BoundaryId::symmetry,
          Functions::ZeroFunction<dim>(dim),
          constraints,
          dof_handler.get_fe().component_mask(normal));
        Point<dim> beside = origin;
        beside[b] += 0.5 * imported_half_extent[b];
        fix_vertex(dof_handler,
                   pinned_vertex(dof_handler, origin),
                   {b, c},
                   tol,
                   constraints);
        fix_vertex(dof_handler,
                   pinned_vertex(dof_handler, beside),
                   {c},
                   tol,
                   constraints);
        return;
      }
      Point<dim> along_x = origin, along_y = origin;
      along_x[0] += 0.5 * imported_half_extent[0];
      along_y[1] += 0.5 * imported_half_extent[1];
      fix_vertex(dof_handler,
                 pinned_vertex(dof_handler, origin),
                 {0, 1, dim - 1},
                 tol,
                 constraints);
      fix_vertex(dof_handler,
                 pinned_vertex(dof_handler, along_x),
                 {1, dim - 1},
                 tol,
                 constraints);
      fix_vertex(dof_handler,
                 pinned_vertex(dof_handler, along_y),
                 {dim - 1},
                 tol,
                 constraints);
      return;
    }

    if (prm.lateral == SceneParameters::Lateral::periodic)
      for (unsigned int d = 0; d + 1 < dim; ++d)
        DoFTools::make_periodicity_constraints(dof_handler,
                                               BoundaryId::side_first + 2 * d,
                                               BoundaryId::side_first + 2 * d
                                                 + 1,
                                               d,
                                               constraints);
    VectorTools::interpolate_boundary_values(dof_handler,
                                             BoundaryId::bottom,
                                             Functions::ZeroFunction<dim>(dim),
                                             constraints);
    if (prm.lateral == SceneParameters::Lateral::sliding)
      for (unsigned int d = 0; d + 1 < dim; ++d)
      {
        const FEValuesExtractors::Scalar normal_component(d);
        const ComponentMask              mask
          = dof_handler.get_fe().component_mask(normal_component);
        for (const unsigned int side : {0u, 1u})
          VectorTools::interpolate_boundary_values(
            dof_handler,
            BoundaryId::side_first + 2 * d + side,
            Functions::ZeroFunction<dim>(dim),
            constraints,
            mask);
      }
  }



  template <int dim>
  double
  Scene<dim>::length_scale() const
  {
    if (prm.type == SceneParameters::Type::ellipsoid)
      return *std::max_element(prm.semi_axes.begin(), prm.semi_axes.end());
    if (prm.type == SceneParameters::Type::box)
      return 1.;
    if (prm.type == SceneParameters::Type::mesh)
    {
      double largest = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        largest = std::max(largest, imported_half_extent[d]);
      return largest;
    }
    return prm.layer_depth;
  }



  template <int dim>
  bool
  Scene<dim>::symmetry_plane(unsigned int &axis, double &position) const
  {
    axis     = symmetry_axis;
    position = symmetry_position;
    return has_symmetry;
  }



  template <int dim>
  const std::vector<std::string> &
  Scene<dim>::mesh_report() const
  {
    return report;
  }



  template <int dim>
  bool
  Scene<dim>::has_closed_surface() const
  {
    return prm.type != SceneParameters::Type::layer;
  }



  template <int dim>
  const SceneParameters &
  Scene<dim>::parameters() const
  {
    return prm;
  }



  template class Scene<2>;
  template class Scene<3>;
} // namespace sulcus
