#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/output/deformed_surface.h>
#include <sulcus/physics/neo_hookean_growth.h>
#include <sulcus/refinement/refinement_indicators.h>
#include <sulcus/refinement/solution_transfer.h>
#include <sulcus/refinement/transfer_guard.h>
#include <sulcus/solver/growth_problem.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sulcus
{
  namespace
  {
    /** "h:mm:ss" */
    std::string
    clock_string(const double seconds)
    {
      const long         s = std::lround(std::max(0., seconds));
      std::ostringstream o;
      o << s / 3600 << ':' << std::setw(2) << std::setfill('0') << (s / 60) % 60
        << ':' << std::setw(2) << std::setfill('0') << s % 60;
      return o.str();
    }

    template <int dim>
    GrowthLaw<dim>
    parsed_growth_law(ParameterHandler &prm)
    {
      GrowthLaw<dim> law;
      law.parse_parameters(prm);
      return law;
    }

    template <int dim>
    ManufacturedSolution<dim>
    parsed_manufactured_solution(ParameterHandler      &prm,
                                 const SceneParameters &scene)
    {
      ManufacturedSolution<dim> m;
      m.parse_parameters(prm);
      const bool box = scene.type == SceneParameters::Type::box;
      if (m.enabled && !box)
        throw InputError("Manufactured solution/Enable",
                         "a manufactured solution needs Scene/Type = box");
      if (box && !m.enabled)
        throw InputError("Scene/Type",
                         "the box scene is only for manufactured solutions "
                         "(set Manufactured solution/Enable = true)");
      return m;
    }
  } // namespace



  template <int dim>
  GrowthProblem<dim>::GrowthProblem(const ProblemParameters &parameters,
                                    ParameterHandler        &handler,
                                    const std::string       &output_directory,
                                    std::ostream            &screen)
      : prm(parameters)
      , output_dir(output_directory)
      , comm(MPI_COMM_WORLD)
      , screen(screen)
      , pcout(screen, Utilities::MPI::this_mpi_process(comm) == 0)
      , growth(parsed_growth_law<dim>(handler))
      , manufactured(parsed_manufactured_solution<dim>(handler, prm.scene))
      , timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times)
      , scene(prm.scene)
      , triangulation(comm,
                      Triangulation<dim>::limit_level_difference_at_vertices)
      , fe(FE_Q<dim>(prm.degree), dim)
      , mapping(prm.degree)
      , quadrature(prm.degree + 1)
      , dof_handler(triangulation)
  {
  }



  template <int dim>
  GrowthProblem<dim>::~GrowthProblem()
  {
    // The linear solver holds ML objects tied to the matrix.
    linear_solver.reset();
    dof_handler.clear();
  }



  template <int dim>
  double
  GrowthProblem<dim>::wall_time() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now()
                                         - start)
      .count();
  }



  template <int dim>
  void
  GrowthProblem<dim>::make_mesh()
  {
    TimerOutput::Scope scope(timer, "mesh");
    scene.create_coarse_mesh(triangulation);
    scene.refine_initial_mesh(triangulation, prm.profile);
    for (const auto &line : scene.mesh_report())
      pcout << "mesh import: " << line << std::endl;
    distance.reinit(triangulation, scene.outer_surface_ids());

    if (prm.scene.type == SceneParameters::Type::mesh)
    {
      // Round-off (a flat face on its own input triangle) printed as 0.
      const auto fidelity = scene.distance_to_input(triangulation, distance);
      const auto print    = [](const double x) { return x < 1e-12 ? 0. : x; };
      pcout << "mesh import: outer boundary at most "
            << print(fidelity.boundary_max) << " (mean "
            << print(fidelity.boundary_mean) << ") from the input surface, "
            << "input surface at most " << print(fidelity.input_max)
            << " (mean " << print(fidelity.input_mean)
            << ") from the outer boundary" << std::endl;
      if (fidelity.boundary_max > 1e-12 || fidelity.input_max > 1e-12)
        pcout << "mesh import: farthest boundary vertex at "
              << fidelity.boundary_worst << ", farthest input vertex at "
              << fidelity.input_worst << std::endl;
    }
    const MeshQuality quality
      = compute_mesh_quality(triangulation, scene.outer_surface_ids());
    std::ostringstream text;
    text.precision(4);
    quality.print(text, prm.profile.thickness(0.));
    pcout << text.str();
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::ofstream(output_dir + "/mesh_quality.txt") << text.str();
    if (!(quality.min_scaled_jacobian > 0.))
    {
      std::ostringstream where;
      where << quality.worst_cell_centre;
      throw InputError(prm.scene.type == SceneParameters::Type::mesh
                         ? prm.scene.import.file
                         : std::string("Scene"),
                       0,
                       "the mesh has an inverted cell (scaled Jacobian "
                         + std::to_string(quality.min_scaled_jacobian) + ") at "
                         + where.str());
    }
  }



  template <int dim>
  void
  GrowthProblem<dim>::setup_system()
  {
    TimerOutput::Scope scope(timer, "setup");
    dof_handler.distribute_dofs(fe);
    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);

    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    scene.add_displacement_constraints(dof_handler, constraints);
    if (manufactured.enabled)
      VectorTools::interpolate_boundary_values(mapping,
                                               dof_handler,
                                               BoundaryId::outer,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints);
    constraints.close();

    {
      AffineConstraints<double> supports(relevant_dofs);
      scene.add_displacement_constraints(dof_handler, supports);
      support_dofs.clear();
      for (const auto i : owned_dofs)
        if (supports.is_constrained(i))
          support_dofs.push_back(i);
    }

    TrilinosWrappers::SparsityPattern sparsity(owned_dofs,
                                               owned_dofs,
                                               relevant_dofs,
                                               comm);
    DoFTools::make_sparsity_pattern(dof_handler,
                                    sparsity,
                                    constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(comm));
    sparsity.compress();
    tangent.reinit(sparsity);
    if (prm.newton.globalisation == NewtonParameters::Globalisation::energy)
    {
      mass.reinit(sparsity);
      assemble_mass_matrix();
    }

    for (auto *v : {&residual, &solution, &old_solution, &older_solution})
      v->reinit(owned_dofs, comm);
    ghosted.reinit(owned_dofs, relevant_dofs, comm);
    ghosted_old.reinit(owned_dofs, relevant_dofs, comm);

    linear_solver = std::make_unique<LinearSolver<dim>>(prm.linear);
    linear_solver->setup(dof_handler, mapping);
  }



  template <int dim>
  void
  GrowthProblem<dim>::compute_growth_points()
  {
    TimerOutput::Scope scope(timer, "distance to surface");
    const unsigned int nq = quadrature.size();
    growth_points.assign(triangulation.n_active_cells() * nq,
                         GrowthPoint<dim>());
    FEValues<dim> fe_values(mapping, fe, quadrature, update_quadrature_points);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        for (unsigned int q = 0; q < nq; ++q)
        {
          const Point<dim> &X = fe_values.quadrature_point(q);
          auto &gp    = growth_points[cell->active_cell_index() * nq + q];
          gp.distance = distance.distance(X, &gp.normal);
          gp.mask     = growth.mask(X);
          gp.noise    = growth.noise(X);
        }
      }
  }



  template <int dim>
  void
  GrowthProblem<dim>::set_time(const double t)
  {
    growth.set_time(t, prm.profile);
    growth_tensors.resize(growth_points.size());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const unsigned int k
            = cell->active_cell_index() * quadrature.size() + q;
          growth_tensors[k] = growth.growth_tensor(growth_points[k]);
        }
    if (manufactured.enabled)
      compute_body_forces(t);
  }



  template <int dim>
  void
  GrowthProblem<dim>::compute_body_forces(const double t)
  {
    manufactured.set_time(t);
    const unsigned int nq = quadrature.size();
    const double       h  = growth.current_thickness();
    body_forces.assign(triangulation.n_active_cells() * nq, Tensor<1, dim>());
    FEValues<dim> fe_values(mapping, fe, quadrature, update_quadrature_points);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        for (unsigned int q = 0; q < nq; ++q)
        {
          const unsigned int k  = cell->active_cell_index() * nq + q;
          const auto        &gp = growth_points[k];
          const double       mu = prm.profile.shear_modulus(gp.distance, h);
          body_forces[k]
            = manufactured.body_force(fe_values.quadrature_point(q),
                                      growth_tensors[k],
                                      mu,
                                      prm.profile.bulk_ratio * mu);
        }
      }
  }



  template <int dim>
  void
  GrowthProblem<dim>::postprocess_step(const double       t,
                                       const unsigned int newton,
                                       const unsigned int linear)
  {
    TimerOutput::Scope scope(timer, "statistics");
    ghosted = solution;
    // Deformed volume ∫ det F dV.
    FEValues<dim>                    fe_values(mapping,
                            fe,
                            quadrature,
                            update_values | update_gradients
                              | update_JxW_values);
    const FEValuesExtractors::Vector disp(0);
    std::vector<Tensor<2, dim>>      grads(quadrature.size());
    std::vector<Tensor<1, dim>>      values(quadrature.size());
    std::vector<Tensor<1, dim>>      old_values(quadrature.size());
    const bool viscous = prm.steps.viscosity > 0. && step > 0;
    double     volume = 0., dissipation = 0.;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        fe_values[disp].get_function_gradients(ghosted, grads);
        if (viscous)
        {
          fe_values[disp].get_function_values(ghosted, values);
          fe_values[disp].get_function_values(ghosted_old, old_values);
        }
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const Tensor<2, dim> F = deformation_gradient(grads[q]);
          volume += determinant(F) * fe_values.JxW(q);
          if (viscous)
            dissipation
              += (values[q] - old_values[q]).norm_square() * fe_values.JxW(q);
        }
      }
    volume = Utilities::MPI::sum(volume, comm);
    // Work of the viscous force (η/Δt) M (u - u_n) over the step.
    if (viscous)
      dissipated_energy += prm.steps.viscosity / dt_older
                           * Utilities::MPI::sum(dissipation, comm);

    DeformedSurface<dim> surface;
    surface.gather(dof_handler, ghosted, scene.outer_surface_ids());
    double       measure = 0., gi = 0.;
    unsigned int contacts = 0;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
    {
      measure = surface.measure();
      // An open surface (the top of a layer block) is traversed twice by
      // the boundary of its convex hull, so its flat state has GI = 1
      // only with the factor 2.
      unsigned int axis;
      double       position;
      if (scene.symmetry_plane(axis, position))
        // A half brain: the whole brain's surface over its hull.
        gi
          = 2. * measure / surface.mirrored_convex_hull_measure(axis, position);
      else
        gi = (scene.has_closed_surface() ? 1. : 2.) * measure
             / surface.convex_hull_measure();
      contacts = surface.count_self_intersections();
    }
    measure  = Utilities::MPI::broadcast(comm, measure, 0);
    gi       = Utilities::MPI::broadcast(comm, gi, 0);
    contacts = Utilities::MPI::broadcast(comm, contacts, 0);
    last_gi  = gi;
    if (contacts > 0 && first_contact_step < 0)
    {
      first_contact_step = step;
      first_contact_t    = t;
      pcout << "note: the outer surface touches itself first at t = " << t
            << " (" << contacts
            << " crossing face pairs; contact is not modelled)" << std::endl;
    }

    // Errors against the manufactured solution (0 without one).
    std::array<double, 2> errors = {{0., 0.}};
    if (manufactured.enabled)
    {
      manufactured.set_time(t);
      const QGauss<dim>           error_quadrature(prm.degree + 2);
      Vector<float>               cellwise(triangulation.n_active_cells());
      const VectorTools::NormType norms[2]
        = {VectorTools::L2_norm, VectorTools::H1_seminorm};
      for (unsigned int k = 0; k < 2; ++k)
      {
        VectorTools::integrate_difference(mapping,
                                          dof_handler,
                                          ghosted,
                                          manufactured,
                                          cellwise,
                                          error_quadrature,
                                          norms[k]);
        errors[k] = VectorTools::compute_global_error(triangulation,
                                                      cellwise,
                                                      norms[k]);
      }
    }
    statistics.add_row({double(step),
                        0.,
                        t,
                        step == 0 ? 0. : dt_older,
                        double(triangulation.n_global_active_cells()),
                        double(dof_handler.n_dofs()),
                        double(newton),
                        double(linear),
                        double(cutbacks),
                        last_energy,
                        measure,
                        volume,
                        gi,
                        last_min_J,
                        wall_time(),
                        prm.profile.thickness(t),
                        dissipated_energy,
                        double(contacts),
                        errors[0],
                        errors[1],
                        support_reaction()});
  }



  template <int dim>
  void
  GrowthProblem<dim>::write_output(const double t, const bool final)
  {
    TimerOutput::Scope scope(timer, "output");
    ghosted                   = solution;
    const std::string counter = Utilities::int_to_string(output_counter, 5);

    if (prm.output.write_surface)
    {
      DeformedSurface<dim> surface;
      surface.gather(dof_handler, ghosted, scene.outer_surface_ids());
      if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        const std::string ext = dim == 2 ? ".vtu" : ".ply";
        surface.write(output_dir + "/surface-" + counter + ext);
        if (final)
        {
          surface.write(output_dir + "/surface-final" + ext);
          if (dim == 2 && prm.output.write_png)
          {
            std::ostringstream title;
            title << "t = " << t << ",  GI = " << std::setprecision(4)
                  << last_gi;
            if (!surface.write_png(output_dir + "/surface-final.png",
                                   title.str()))
              pcout << "note: gnuplot not found, no PNG written" << std::endl;
          }
        }
      }
    }

    if (prm.output.write_solution)
    {
      // Cell averages of the point quantities.
      const unsigned int nq = quadrature.size();
      const unsigned int nc = triangulation.n_active_cells();
      Vector<float>      J(nc), s(nc), mu(nc), d(nc), stress(nc), rank(nc),
        level(nc);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(nq);
      MaterialResponse<dim>            response;
      growth.set_time(t, prm.profile);
      const double h = growth.current_thickness();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          const unsigned int c = cell->active_cell_index();
          fe_values.reinit(cell);
          fe_values[disp].get_function_gradients(ghosted, grads);
          for (unsigned int q = 0; q < nq; ++q)
          {
            const Tensor<2, dim> F  = deformation_gradient(grads[q]);
            const auto          &gp = growth_points[c * nq + q];
            const double         m  = prm.profile.shear_modulus(gp.distance, h);
            const auto           G  = growth.growth_tensor(gp);
            const double         detF = determinant(F);
            J[c] += detF / nq;
            s[c] += G.stretch / nq;
            mu[c] += m / nq;
            d[c] += gp.distance / nq;
            if (NeoHookeanGrowth<dim>::evaluate(
                  F, G, m, prm.profile.bulk_ratio * m, false, response))
            {
              // Norm of the deviatoric in-plane Cauchy stress.
              const Tensor<2, dim> sigma = response.P * transpose(F) / detF;
              const Tensor<2, dim> dev
                = sigma - trace(sigma) / dim * unit_symmetric_tensor<dim>();
              stress[c] += dev.norm() / nq;
            }
          }
          rank[c]  = Utilities::MPI::this_mpi_process(comm);
          level[c] = cell->level();
        }

      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        kind(dim, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(ghosted,
                               std::vector<std::string>(dim, "displacement"),
                               DataOut<dim>::type_dof_data,
                               kind);
      data_out.add_data_vector(J, "J");
      data_out.add_data_vector(s, "growth_stretch");
      data_out.add_data_vector(mu, "mu");
      data_out.add_data_vector(d, "distance");
      data_out.add_data_vector(stress, "stress");
      data_out.add_data_vector(rank, "rank");
      data_out.add_data_vector(level, "level");
      data_out.build_patches(mapping, prm.degree);
      // solution-NNNNN.R.vtu per rank and solution-NNNNN.pvtu
      // (DESIGN.md §2; deal.II's write_vtu_with_pvtu_record would put an
      // underscore before the counter).
      const std::string  stem    = "solution-" + counter;
      const unsigned int rank_id = Utilities::MPI::this_mpi_process(comm);
      {
        std::ofstream piece(output_dir + "/" + stem + "."
                            + Utilities::int_to_string(rank_id) + ".vtu");
        data_out.write_vtu(piece);
      }
      if (rank_id == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < Utilities::MPI::n_mpi_processes(comm); ++r)
          pieces.push_back(stem + "." + Utilities::int_to_string(r) + ".vtu");
        std::ofstream pvtu(output_dir + "/" + stem + ".pvtu");
        data_out.write_pvtu_record(pvtu, pieces);
      }
      const std::string name = stem + ".pvtu";
      pvd_records.emplace_back(t, name);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(output_dir + "/solution.pvd");
        DataOutBase::write_pvd_record(pvd, pvd_records);
      }
    }
    ++output_counter;
  }



  template <int dim>
  void
  GrowthProblem<dim>::print_progress(const double t) const
  {
    const double       elapsed = wall_time();
    const double       end     = prm.steps.end_time;
    std::ostringstream line;
    line << "step " << step << "  t=" << std::fixed << std::setprecision(3) << t
         << " (" << std::lround(100. * t / end) << "%)  cells "
         << triangulation.n_global_active_cells() << "  dofs "
         << dof_handler.n_dofs() << "  newton " << last_newton << "  lin "
         << last_linear << "  min J " << std::setprecision(2) << last_min_J
         << "  GI " << last_gi << "  " << clock_string(elapsed) << " eta "
         << clock_string(t > 0. ? elapsed * (end - t) / t : 0.);
    pcout << line.str() << std::endl;
  }



  template <int dim>
  void
  GrowthProblem<dim>::rebuild_after_refinement()
  {
    scene.fit_to_surface(triangulation);
    {
      TimerOutput::Scope scope(timer, "distance to surface");
      distance.reinit(triangulation, scene.outer_surface_ids());
    }
    setup_system();
    compute_growth_points();
  }



  template <int dim>
  bool
  GrowthProblem<dim>::adapt_mesh(const double t, const bool initial)
  {
    using Demand       = typename RefinementStrategy<dim>::Demand;
    const auto  &ap    = prm.adaptivity;
    const double h     = prm.profile.thickness(t);
    const auto   cells = triangulation.n_global_active_cells();
    const auto   dofs  = dof_handler.n_dofs();

    std::vector<Demand> demands;
    {
      TimerOutput::Scope scope(timer, "refinement indicators");
      Vector<float>      nearest, depth;
      if (initial || ap.layer || ap.sulcus)
        layer_geometry(triangulation, distance, nearest, depth);
      if (initial || ap.layer)
      {
        demands.push_back(
          refinement->layer_demand(triangulation, nearest, depth, h));
        // The initial mesh is what the user asked for: only add cells.
        if (initial)
          for (auto &d : demands.back())
            d = std::max<signed char>(d, 0);
      }
      if (!initial)
      {
        ghosted = solution;
        if (ap.sulcus)
          demands.push_back(refinement->compression_demand(
            triangulation,
            elastic_compression(
              mapping, dof_handler, ghosted, quadrature, growth_tensors),
            nearest,
            h));
        if (ap.kelly)
          demands.push_back(refinement->estimate_demand(
            triangulation,
            kelly_indicator(
              mapping, dof_handler, ghosted, distance, prm.profile, h)));
      }
    }
    // Cells and families whose transfer would invert the state are left
    // as they are (TransferGuard).
    TransferGuard<dim> guard(mapping, dof_handler, quadrature, ghosted);
    const auto         may_refine
      = [&guard](const auto &cell) { return guard.may_refine(cell); };
    const auto may_coarsen
      = [&guard](const auto &cell) { return guard.may_coarsen(cell); };
    using Veto = typename RefinementStrategy<dim>::Veto;
    if (refinement->mark(triangulation,
                         demands,
                         initial ? Veto() : Veto(may_refine),
                         initial ? Veto() : Veto(may_coarsen))
        == 0)
      return false;

    {
      TimerOutput::Scope scope(timer, "adapt mesh");
      refine_with_transfer(triangulation,
                           dof_handler,
                           {&solution, &old_solution, &older_solution},
                           [this]() { rebuild_after_refinement(); });
      for (auto *v : {&solution, &old_solution, &older_solution})
        constraints.distribute(*v);
    }
    set_time(t);

    // The transferred state on the new mesh, then the same t re-solved from
    // it: the two energy changes are the interpolation error and what the
    // new cells resolve (DESIGN.md: no jump beyond the discretisation
    // error).
    const double   before      = last_energy;
    const Assembly transferred = assemble(solution, false);
    double         after       = transferred.energy;
    unsigned int   newton      = 0;
    if (!initial)
    {
      old_solution         = solution;
      ghosted_old          = old_solution;
      const NewtonResult r = solve_step(t);
      newton               = r.iterations;
      if (r.converged)
        after = last_energy;
      else
      {
        solution = old_solution;
        pcout << "note: re-equilibration after adaptation at t = " << t
              << " failed (" << r.failure
              << "); growth continues from the transferred state" << std::endl;
      }
    }
    last_energy = after;

    const double across
      = min_cells_across(triangulation, distance, h, ap.layer_depth * h);
    const auto relative = [&](const double e)
    { return std::abs(before) > 0. ? (e - before) / std::abs(before) : 0.; };
    std::ostringstream line;
    line << "adapt at t=" << std::setprecision(4) << t << ": cells " << cells
         << " -> " << triangulation.n_global_active_cells() << ", dofs " << dofs
         << " -> " << dof_handler.n_dofs() << ", cells across h "
         << std::setprecision(3) << across;
    if (!initial)
      line << ", energy " << std::setprecision(8) << before << " -> "
           << transferred.energy << " (transfer, " << std::setprecision(2)
           << relative(transferred.energy) << ") -> " << std::setprecision(8)
           << after << " (re-equilibrated, " << std::setprecision(2)
           << relative(after) << ", newton " << newton << ")";
    pcout << line.str() << std::endl;
    if (adaptation_log.is_open())
      adaptation_log << std::setprecision(10) << t << ',' << cells << ','
                     << triangulation.n_global_active_cells() << ',' << dofs
                     << ',' << dof_handler.n_dofs() << ',' << before << ','
                     << transferred.energy << ',' << after << ',' << newton
                     << ',' << across << std::endl;
    return true;
  }



  template <int dim>
  void
  GrowthProblem<dim>::adapt_initial_mesh()
  {
    const auto        &ap    = prm.adaptivity;
    const int          level = ap.minimum_level;
    const unsigned int min   = level < 0 ? prm.scene.global_refinements : level;
    refinement = std::make_unique<RefinementStrategy<dim>>(ap, min);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
    {
      adaptation_log.open(output_dir + "/adaptation.csv");
      adaptation_log << "t,cells_before,cells_after,dofs_before,dofs_after,"
                        "energy_before,energy_transferred,energy_equilibrated,"
                        "newton_iterations,min_cells_across_h"
                     << std::endl;
    }
    if (!ap.adapt_initial_mesh)
      return;
    for (unsigned int k = 0; k <= ap.maximum_level && adapt_mesh(0., true); ++k)
      ;
    if (ap.layer)
    {
      const double h = prm.profile.thickness(0.);
      const double across
        = min_cells_across(triangulation, distance, h, ap.layer_depth * h);
      if (across < ap.cells_across)
        pcout << "note: the maximum level " << ap.maximum_level
              << " stops the layer criterion at " << std::setprecision(3)
              << across << " cells across h(0) instead of " << ap.cells_across
              << std::endl;
    }
  }



  template <int dim>
  void
  GrowthProblem<dim>::build_initial_state()
  {
    start = std::chrono::steady_clock::now();
    make_mesh();
    setup_system();
    compute_growth_points();
    set_time(0.);
    if (prm.adaptivity.enabled)
      adapt_initial_mesh();
  }



  template <int dim>
  void
  GrowthProblem<dim>::write_mesh()
  {
    build_initial_state();
    pcout << "sulcus: mesh of " << triangulation.n_global_active_cells()
          << " cells, " << dof_handler.n_dofs() << " dofs, built in "
          << std::setprecision(3) << wall_time() << " s" << std::endl;
    write_output(0., true);
  }



  template <int dim>
  std::string
  GrowthProblem<dim>::run()
  {
    build_initial_state();
    statistics.open(output_dir + "/statistics.csv",
                    Utilities::MPI::this_mpi_process(comm) == 0);

    pcout << "sulcus: " << dim << "D, Q" << prm.degree << ", "
          << triangulation.n_global_active_cells() << " cells, "
          << dof_handler.n_dofs() << " dofs, "
          << Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s), "
          << distance.n_simplices() << " surface simplices, schedule "
          << (growth.schedule == GrowthLaw<dim>::Schedule::rate ? "rate"
                                                                : "ratio")
          << std::endl;

    double         t       = 0.;
    const Assembly initial = assemble(solution, false);
    last_energy            = initial.energy;
    last_min_J             = initial.min_J;
    postprocess_step(0., 0, 0);
    if (prm.output.interval > 0.)
      write_output(0., false);
    next_output_time = prm.output.interval;

    const double end                  = prm.steps.end_time;
    dt                                = prm.steps.initial_step;
    unsigned int consecutive_cutbacks = 0;
    cutbacks                          = 0;
    while (t < end - 1e-12)
    {
      dt           = std::min(dt, end - t);
      old_solution = solution;
      ghosted_old  = old_solution;
      if (prm.newton.extrapolate && step > 0 && dt_older > 0.)
      {
        solution.add(dt / dt_older, old_solution);
        solution.add(-dt / dt_older, older_solution);
      }
      const NewtonResult r = solve_step(t + dt);
      if (r.converged)
      {
        older_solution = old_solution;
        dt_older       = dt;
        t += dt;
        ++step;
        last_newton = r.iterations;
        last_linear = r.linear_iterations;
        postprocess_step(t, r.iterations, r.linear_iterations);
        print_progress(t);
        const bool last = t >= end - 1e-12;
        if (!last && prm.output.interval > 0. && t >= next_output_time - 1e-12)
        {
          write_output(t, false);
          while (next_output_time <= t + 1e-12)
            next_output_time += prm.output.interval;
        }
        if (r.iterations <= prm.steps.easy_newton)
          dt = std::min(dt * prm.steps.growth_factor, prm.steps.maximum_step);
        // Short steps or cut-backs mean the state is snapping from one
        // branch to another: a mesh change there would perturb the path
        // (and the transfer of a crease may invert cells), so adaptation
        // waits until the steps are long again.
        if (prm.adaptivity.enabled)
          ++steps_since_adaptation;
        const bool snapping
          = cutbacks > 0 || dt_older < 0.1 * prm.steps.maximum_step;
        if (!last && prm.adaptivity.enabled
            && steps_since_adaptation >= prm.adaptivity.interval && !snapping)
        {
          adapt_mesh(t, false);
          steps_since_adaptation = 0;
        }
        cutbacks             = 0;
        consecutive_cutbacks = 0;
      }
      else
      {
        solution = old_solution;
        ++cutbacks;
        ++consecutive_cutbacks;
        pcout << "  cut back at t=" << t + dt << ": " << r.failure << "; dt "
              << dt << " -> " << dt / 2 << std::endl;
        dt /= 2.;
        if (consecutive_cutbacks > prm.steps.max_cutbacks
            || dt < prm.steps.minimum_step)
        {
          write_output(t, true);
          std::ostringstream s;
          s << "cannot grow past t = " << t << ": " << r.failure
            << " even with dt = " << 2 * dt << " after " << consecutive_cutbacks
            << " cut-backs; the last converged state is written";
          timer.print_summary();
          return s.str();
        }
      }
    }
    write_output(t, true);
    if (first_contact_step < 0)
      pcout << "note: no self-contact of the outer surface up to t = " << t
            << std::endl;
    timer.print_summary();
    return std::string();
  }



  template class GrowthProblem<2>;
  template class GrowthProblem<3>;
} // namespace sulcus
