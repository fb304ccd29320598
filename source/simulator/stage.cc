#include <deal.II/base/mpi.h>

#include <sulcus/base/input_error.h>
#include <sulcus/geometry/mesh_quality.h>
#include <sulcus/geometry/registration.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/geometry/surface_distance.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/output/checkpoint_mesh.h>
#include <sulcus/postprocess/postprocessor_list.h>
#include <sulcus/refinement/mesh_adaptor.h>
#include <sulcus/simulator/checkpoint.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/run_context.h>
#include <sulcus/simulator/stage.h>
#include <sulcus/solver/time_integrator.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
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
    namespace fs = std::filesystem;

    /** Copy the CSV records (statistics.csv, ...) from @p from to @p to. */
    void
    copy_records(const fs::path &from, const fs::path &to)
    {
      for (const auto &entry : fs::directory_iterator(from))
        if (entry.is_regular_file() && entry.path().extension() == ".csv")
          fs::copy_file(entry.path(),
                        to / entry.path().filename(),
                        fs::copy_options::overwrite_existing);
    }

    /** Whether two fingerprints agree to round-off. */
    bool
    same_fingerprint(const std::vector<double> &a, const std::vector<double> &b)
    {
      if (a.size() != b.size())
        return false;
      for (unsigned int i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-10 * std::max(1., std::abs(a[i])))
          return false;
      return true;
    }
  } // namespace



  std::string
  stage_directory(const std::string &output_directory,
                  const unsigned int number)
  {
    return number <= 1 ? output_directory
                       : output_directory + "/stage-" + std::to_string(number);
  }



  template <int dim>
  Stage<dim>::Stage(const unsigned int       index,
                    const StageDescription  &description,
                    const ProblemParameters &parameters,
                    ParameterHandler        &prm,
                    RunContext              &context)
      : index(index)
      , description(description)
      , parameters(parameters)
      , context(context)
      , directory(stage_directory(context.output_directory, index + 1))
      , scene_(Scene<dim>::create(prm))
      , model(std::make_unique<Model<dim>>(prm,
                                           parameters.profile,
                                           *scene_,
                                           context.timer))
      , integrator(TimeIntegrator<dim>::create(prm))
      , postprocessors(std::make_unique<PostprocessorList<dim>>(prm))
      , t_end(description.end_time)
  {
  }



  template <int dim>
  Stage<dim>::Stage(const unsigned int      index,
                    const StageDescription &description,
                    Stage                 &&previous)
      : index(index)
      , description(description)
      , parameters(previous.parameters)
      , context(previous.context)
      , directory(previous.directory)
      , scene_(std::move(previous.scene_))
      , model(std::move(previous.model))
      , integrator(std::move(previous.integrator))
      , postprocessors(std::move(previous.postprocessors))
      , disc(std::move(previous.disc))
      , access(std::move(previous.access))
      , adaptor(std::move(previous.adaptor))
      , t(previous.t)
      , t_end(description.end_time)
      , state(previous.state)
      , coarse_print(std::move(previous.coarse_print))
      , placement(std::move(previous.placement))
  {
  }



  template <int dim>
  Stage<dim>::~Stage() = default;



  template <int dim>
  const std::string &
  Stage<dim>::output_directory() const
  {
    return directory;
  }



  template <int dim>
  void
  Stage<dim>::build(Stage *previous)
  {
    if (description.start == StageDescription::Start::previous)
      return;
    if (context.is_root())
      fs::create_directories(directory);
    MPI_Barrier(context.comm);
    if (description.start == StageDescription::Start::reset)
    {
      AssertThrow(previous != nullptr,
                  ExcMessage("a reset stage needs the previous stage"));
      std::vector<Tensor<2, dim>> stress = take_deformed_mesh(*previous);
      attach(false);
      make_system(false);
      if (description.keep_stress)
        model->points().set_prestrain(std::move(stress));
      // The contact skin keeps its size: measured on the grown surface it
      // would push closed sulci open (doc/theory.md).
      model->keep_law_of(*previous->model);
      return;
    }
    disc
      = std::make_unique<Discretisation<dim>>(context.comm, parameters.degree);
    {
      TimerOutput::Scope scope(context.timer, "mesh");
      scene_->create_coarse_mesh(disc->triangulation);
      if (previous
          && description.registration != StageDescription::Registration::none)
        place_onto(*previous);
      coarse_print = coarse_fingerprint();
      parameters.initial_refinement.apply(disc->triangulation,
                                          *scene_,
                                          parameters.profile.thickness(0.));
      disc->update_distance(*scene_);
      report_mesh();
    }
    {
      TimerOutput::Scope scope(context.timer, "setup");
      disc->setup_dofs(*scene_);
    }
    attach(false);
    make_system(false);
    if (adaptor)
      adaptor->adapt_initial_mesh();
  }



  template <int dim>
  std::vector<Tensor<2, dim>>
  Stage<dim>::take_deformed_mesh(Stage &previous)
  {
    TimerOutput::Scope            scope(context.timer, "mesh");
    TrilinosWrappers::MPI::Vector u;
    previous.disc->reinit_ghosted(u);
    u = previous.integrator->solution();
    std::vector<Tensor<2, dim>> stress;
    if (description.keep_stress)
      stress = previous.model->elastic_distortions(u, previous.t);
    scene_       = std::move(previous.scene_);
    disc         = std::move(previous.disc);
    coarse_print = previous.coarse_print;
    placement    = previous.placement;
    model->use_scene(*scene_);

    // Each vertex of the owned and ghost cells once, by its displacement
    // (hanging vertices by their constrained values); artificial cells are
    // not used on this rank.
    auto             &tria = disc->triangulation;
    std::vector<bool> moved(tria.n_vertices(), false);
    for (const auto &cell : disc->dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned int v : cell->vertex_indices())
          if (!moved[cell->vertex_index(v)])
          {
            moved[cell->vertex_index(v)] = true;
            Tensor<1, dim> d;
            for (unsigned int c = 0; c < dim; ++c)
              d[c] = u(cell->vertex_dof_index(v, c));
            cell->vertex(v) += d;
          }
    // The scene's manifolds describe the old shape: cells are straight
    // between their moved vertices now.
    tria.reset_all_manifolds();
    disc->update_distance(*scene_);
    disc->setup_dofs(*scene_);

    const MeshQuality quality
      = compute_mesh_quality(tria, scene_->outer_surface_ids());
    std::ostringstream text;
    text.precision(4);
    quality.print(text, parameters.profile.thickness(0.));
    context.pcout << "stage " << index + 1 << ": the deformed body of stage "
                  << index << " at t = " << previous.t
                  << (description.keep_stress
                        ? " as a new reference that keeps its stress"
                        : " as a stress-free reference")
                  << std::endl
                  << text.str();
    if (context.is_root())
      std::ofstream(directory + "/mesh_quality.txt") << text.str();
    return stress;
  }



  template <int dim>
  void
  Stage<dim>::attach(const bool resumed)
  {
    model->initialize(*disc);
    IntegratorAccess<dim> integrator_access{
      *disc, *model, *scene_, context.timer, context.pcout, directory};
    integrator_access.resumed = resumed;
    integrator->initialize(integrator_access);
  }



  template <int dim>
  void
  Stage<dim>::make_system(const bool resumed)
  {
    model->reinit();
    integrator->reinit();
    model->set_time(0., 0.);
    access = std::make_unique<PostprocessAccess<dim>>(*disc,
                                                      *model,
                                                      *scene_,
                                                      integrator->solution(),
                                                      directory,
                                                      context.pcout,
                                                      context.timer,
                                                      [&c = context]() {
                                                        return c.wall_time();
                                                      });
    postprocessors->initialize(*access);

    if (parameters.adaptivity.enabled)
    {
      // The rebuild captures the stage's objects, not the stage, so that a
      // continued stage can take the adaptor over.
      auto *s     = scene_.get();
      auto *d     = disc.get();
      auto *m     = model.get();
      auto *i     = integrator.get();
      auto &timer = context.timer;
      adaptor     = std::make_unique<MeshAdaptor<dim>>(
        parameters.adaptivity,
        parameters.initial_refinement.global_refinements,
        *disc,
        *model,
        *integrator,
        [s, d, m, i, &timer]()
        {
          s->fit_to_surface(d->triangulation);
          {
            TimerOutput::Scope scope(timer, "distance to surface");
            d->update_distance(*s);
          }
          {
            TimerOutput::Scope scope(timer, "setup");
            d->setup_dofs(*s);
          }
          m->reinit();
          i->reinit();
        },
        directory,
        context.timer,
        context.pcout,
        resumed);
    }
  }



  template <int dim>
  void
  Stage<dim>::report_mesh() const
  {
    for (const auto &line :
         scene_->mesh_report(disc->triangulation, disc->distance))
      context.pcout << "mesh import: " << line << std::endl;
    const MeshQuality quality
      = compute_mesh_quality(disc->triangulation, scene_->outer_surface_ids());
    std::ostringstream text;
    text.precision(4);
    quality.print(text, parameters.profile.thickness(0.));
    context.pcout << text.str();
    if (context.is_root())
      std::ofstream(directory + "/mesh_quality.txt") << text.str();
    if (!(quality.min_scaled_jacobian > 0.))
    {
      std::ostringstream where;
      where << quality.worst_cell_centre;
      throw InputError(scene_->mesh_source(),
                       0,
                       "the mesh has an inverted cell (scaled Jacobian "
                         + std::to_string(quality.min_scaled_jacobian) + ") at "
                         + where.str());
    }
  }



  template <int dim>
  void
  Stage<dim>::place_onto(Stage &previous)
  {
    // The fit is computed on rank 0, which holds the previous stage's
    // deformed surface; every rank holds the whole coarse mesh.
    const DeformedSurface<dim> &surface = previous.access->surface();
    std::vector<double>         numbers;
    std::ostringstream          log;
    if (context.is_root())
    {
      SurfaceDistance<dim> target;
      target.reinit(surface.simplices());
      const auto              ids = scene_->outer_surface_ids();
      std::vector<bool>       seen(disc->triangulation.n_vertices(), false);
      std::vector<Point<dim>> points;
      for (const auto &cell : disc->triangulation.cell_iterators_on_level(0))
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && ids.count(cell->face(f)->boundary_id()) > 0)
            for (const unsigned int v : cell->face(f)->vertex_indices())
              if (!seen[cell->face(f)->vertex_index(v)])
              {
                seen[cell->face(f)->vertex_index(v)] = true;
                points.push_back(cell->face(f)->vertex(v));
              }
      FitReport            fit;
      const Placement<dim> p
        = fit_placement(points,
                        target,
                        description.registration
                          == StageDescription::Registration::rigid_and_scale,
                        scene_->symmetry_plane(),
                        fit);
      numbers = p.to_numbers();
      log << "stage " << index + 1 << ": placed onto the outer surface of "
          << "stage " << index << " at t = " << previous.t << ": rotated by "
          << p.angle() << " degrees, shifted by " << p.shift << ", scaled by "
          << p.scale << "; rms distance of its " << fit.n_points
          << " outer vertices " << fit.rms_before << " -> " << fit.rms_after
          << (fit.converged ? ""
                            : " (closest-point iterations stopped at "
                                + std::to_string(fit.iterations) + ")")
          << std::endl;
    }
    placement = Utilities::MPI::broadcast(context.comm, numbers, 0);
    scene_->place(disc->triangulation, Placement<dim>::from_numbers(placement));
    context.pcout << log.str();
  }



  template <int dim>
  void
  Stage<dim>::write_initial_state()
  {
    context.pcout << "sulcus: mesh of "
                  << disc->triangulation.n_global_active_cells() << " cells, "
                  << disc->dof_handler.n_dofs() << " dofs, built in "
                  << std::setprecision(3) << context.wall_time() << " s"
                  << std::endl;
    report_memory("before output");
    Statistics unused;
    StepInfo   info;
    info.stage = index;
    info.final = true;
    postprocessors->execute(*access, info, unused);
    report_memory("after output");
  }



  template <int dim>
  void
  Stage<dim>::report_memory(const std::string &when) const
  {
    // Summed over the ranks and divided by the global cells, so that the
    // numbers are those of the whole run at any number of ranks.
    Utilities::System::MemoryStats stats;
    Utilities::System::get_memory_stats(stats);
    const double cells    = disc->triangulation.n_global_active_cells();
    const auto   per_cell = [&](const double bytes)
    { return Utilities::MPI::sum(bytes, disc->comm) / cells; };
    std::ostringstream line;
    line << std::fixed << std::setprecision(0)
         << "memory: per cell, summed over the ranks, " << when
         << ": triangulation "
         << per_cell(disc->triangulation.memory_consumption())
         << " B, DoF handler "
         << per_cell(disc->dof_handler.memory_consumption())
         << " B, constraints "
         << per_cell(disc->constraints.memory_consumption())
         << " B, material points "
         << per_cell(model->points().memory_consumption())
         << " B, matrix-free force "
         << per_cell(double(model->matrix_free_memory_per_cell())
                     * disc->triangulation.n_locally_owned_active_cells())
         << " B, integrator " << per_cell(integrator->memory_consumption())
         << " B; resident " << per_cell(1024. * stats.VmRSS)
         << " B, peak resident " << per_cell(1024. * stats.VmHWM) << " B";
    context.pcout << line.str() << std::endl;
  }



  template <int dim>
  void
  Stage<dim>::print_progress(const unsigned int   step,
                             const StepReport    &report,
                             const double         gi,
                             const StatisticsRow &row) const
  {
    const double       elapsed = context.wall_time();
    std::ostringstream line;
    line << "step " << step << "  t=" << std::fixed << std::setprecision(3) << t
         << " (" << std::lround(100. * t / t_end) << "%)  cells "
         << disc->triangulation.n_global_active_cells() << "  dofs "
         << disc->dof_handler.n_dofs();
    if (report.explicit_steps > 0)
      line << "  explicit steps " << report.explicit_steps;
    else
      line << "  newton " << report.newton_iterations << "  lin "
           << report.linear_iterations;
    line << "  min J " << std::setprecision(2) << report.state.min_J << "  GI "
         << gi << "  " << clock_string(elapsed) << " eta "
         << clock_string(t > 0. ? elapsed * (t_end - t) / t : 0.);
    const auto pairs = row.find("contact_pairs");
    const auto depth = row.find("max_relative_penetration");
    if (pairs != row.end() && depth != row.end())
      line << "  contacts " << std::lround(pairs->second) << " pen "
           << std::setprecision(2) << 100. * depth->second << "%";
    context.pcout << line.str() << std::endl;
  }



  template <int dim>
  std::string
  Stage<dim>::run(Statistics         &statistics,
                  unsigned int       &step,
                  CheckpointSchedule *checkpoints)
  {
    const auto &growth = model->growth();
    context.pcout << "sulcus: " << dim << "D, Q" << parameters.degree << ", "
                  << disc->triangulation.n_global_active_cells() << " cells, "
                  << disc->dof_handler.n_dofs() << " dofs, "
                  << Utilities::MPI::n_mpi_processes(context.comm)
                  << " MPI rank(s), " << disc->distance.n_simplices()
                  << " surface simplices, schedule "
                  << (growth.schedule == GrowthLaw<dim>::Schedule::rate
                        ? "rate"
                        : "ratio")
                  << std::endl;

    StepInfo info;
    info.stage = index;
    double gi  = 1.;
    if (description.start != StageDescription::Start::previous && !resumed)
    {
      state      = integrator->start(t);
      info.step  = step;
      info.t     = t;
      info.state = state;
      postprocessors->execute(*access, info, statistics);
    }

    while (t < t_end - 1e-12)
    {
      const StepReport report = integrator->advance(t, t_end);
      if (!report.accepted)
      {
        info        = StepInfo();
        info.stage  = index;
        info.step   = step;
        info.t      = t;
        info.state  = state;
        info.final  = true;
        info.failed = true;
        postprocessors->execute(*access, info, statistics);
        context.timer.print_summary();
        return report.failure;
      }
      t     = report.t;
      state = report.state;
      ++step;
      info.step      = step;
      info.t         = t;
      info.report    = &report;
      info.state     = state;
      info.last_step = t >= t_end - 1e-12;
      const StatisticsRow row
        = postprocessors->execute(*access, info, statistics);
      if (const auto g = row.find("gyrification_index"); g != row.end())
        gi = g->second;
      print_progress(step, report, gi, row);
      if (adaptor)
        adaptor->step_accepted(t, info.last_step, state.energy);
      info.report = nullptr;
      if (checkpoints
          && checkpoints->due(step, context.wall_time(), context.comm))
      {
        write_checkpoint(step, *checkpoints);
        if (checkpoints->stops_after(step))
        {
          stopped_ = true;
          return std::string();
        }
      }
    }
    info.step      = step;
    info.t         = t;
    info.final     = true;
    info.last_step = false;
    postprocessors->execute(*access, info, statistics);
    return std::string();
  }



  template <int dim>
  bool
  Stage<dim>::stopped() const
  {
    return stopped_;
  }



  template <int dim>
  const Scene<dim> &
  Stage<dim>::scene() const
  {
    return *scene_;
  }



  template <int dim>
  std::vector<double>
  Stage<dim>::coarse_fingerprint() const
  {
    const auto         &tria = disc->triangulation;
    std::vector<double> print{static_cast<double>(tria.n_cells(0)),
                              static_cast<double>(tria.n_vertices())};
    print.resize(2 + dim + 1, 0.);
    const auto &vertices = tria.get_vertices();
    for (unsigned int v = 0; v < vertices.size(); ++v)
    {
      for (unsigned int c = 0; c < dim; ++c)
        print[2 + c] += vertices[v][c];
      // Weighted by the index, so that a reordering shows.
      print[2 + dim] += (v + 1.) * vertices[v].norm();
    }
    return print;
  }



  template <int dim>
  void
  Stage<dim>::write_checkpoint(const unsigned int  step,
                               CheckpointSchedule &checkpoints)
  {
    TimerOutput::Scope scope(context.timer, "checkpoint");
    const double       started = context.wall_time();
    const std::string  final
      = checkpoint_directory(context.output_directory, step);
    const std::string partial = final + ".partial";
    if (context.is_root())
    {
      fs::remove_all(partial);
      fs::create_directories(partial);
    }
    MPI_Barrier(context.comm);
    // Rebuilt by restore() below.
    model->release_matrix_free();
    {
      // The pre-strain of a stage that kept its stress goes with the mesh,
      // as a DG field that gives back the point values (HistoryTransfer).
      HistoryTransfer<dim>                 prestrain(disc->dof_handler,
                                     disc->quadrature,
                                     parameters.degree,
                                     model->points());
      std::vector<TransferredVectors<dim>> fields{
        {&disc->dof_handler, integrator->state_vectors()}};
      if (prestrain.active())
        fields.push_back(
          {&prestrain.field_dof_handler(), {&prestrain.field()}});
      save_mesh_with_fields(disc->triangulation, fields, partial + "/mesh");
    }

    CheckpointRecord record;
    record.set("stage.index", index);
    record.set("stage.step", step);
    record.set("stage.t", t);
    record.set("stage.energy", state.energy);
    record.set("stage.potential", state.potential);
    record.set("stage.min_J", state.min_J);
    record.set("stage.residual_norm", state.residual_norm);
    record.set("stage.wall_time", started);
    record.set("mesh.coarse", coarse_print);
    if (!placement.empty())
      record.set("stage.placement", placement);
    record.set("mesh.cells", disc->triangulation.n_global_active_cells());
    record.set("mesh.dofs", disc->dof_handler.n_dofs());
    record.set("run.ranks", Utilities::MPI::n_mpi_processes(context.comm));
    integrator->save_state(record);
    model->save_state(record);
    postprocessors->save_state(record);
    if (adaptor)
      adaptor->save_state(record);
    if (context.is_root())
    {
      copy_records(context.output_directory, partial);
      if (directory != context.output_directory)
      {
        fs::create_directories(partial + "/stage");
        copy_records(directory, partial + "/stage");
      }
      // The record last: a folder without it is not a checkpoint.
      record.write(partial + "/" + checkpoint_record_name);
      commit_checkpoint(partial, final, checkpoints.parameters().keep);
    }
    MPI_Barrier(context.comm);
    checkpoints.written(context.wall_time());
    restore(record);
    context.pcout << "checkpoint: step " << step << ", t = " << t << ", "
                  << final << " (" << std::setprecision(3)
                  << context.wall_time() - started << " s)" << std::endl;
  }



  template <int dim>
  void
  Stage<dim>::restore(const CheckpointRecord &record)
  {
    t                   = record.number("stage.t");
    state               = Assembly();
    state.energy        = record.number("stage.energy");
    state.potential     = record.number("stage.potential");
    state.min_J         = record.number("stage.min_J");
    state.residual_norm = record.number("stage.residual_norm");
    // The mesh is unchanged: the points keep their geometry and
    // pre-strain; the matrix-free force keeps its data, or builds them
    // again if the checkpoint's save freed them.
    model->reinit(false);
    integrator->reinit();
    model->set_time(t, 0.);
    integrator->load_state(record);
    model->load_state(record);
    postprocessors->load_state(record);
    if (adaptor)
      adaptor->load_state(record);
  }



  template <int dim>
  void
  Stage<dim>::resume(const std::string      &directory,
                     const CheckpointRecord &record)
  {
    resumed                  = true;
    const std::string source = directory + "/" + checkpoint_record_name;
    // The records as they were at the checkpoint: rows written after it
    // (by a run that went on, or was killed) are dropped.
    if (context.is_root())
    {
      copy_records(directory, context.output_directory);
      if (this->directory != context.output_directory)
      {
        fs::create_directories(this->directory);
        if (fs::exists(directory + "/stage"))
          copy_records(directory + "/stage", this->directory);
      }
    }
    MPI_Barrier(context.comm);

    disc
      = std::make_unique<Discretisation<dim>>(context.comm, parameters.degree);
    std::unique_ptr<HistoryTransfer<dim>> prestrain;
    {
      TimerOutput::Scope scope(context.timer, "mesh");
      scene_->create_coarse_mesh(disc->triangulation);
      // A reset stage's cells are straight between the saved vertices.
      if (description.start == StageDescription::Start::reset)
        disc->triangulation.reset_all_manifolds();
      if (record.has("stage.placement"))
      {
        placement = record.numbers("stage.placement");
        scene_->place(disc->triangulation,
                      Placement<dim>::from_numbers(placement));
      }
      coarse_print = coarse_fingerprint();
      if (!same_fingerprint(coarse_print, record.numbers("mesh.coarse")))
        throw InputError(source,
                         0,
                         "the checkpoint was written on another coarse mesh "
                         "than this parameter file makes; resume with the "
                         "parameter file of the run that wrote it");
      std::vector<TransferredVectors<dim>> fields{
        {&disc->dof_handler, integrator->state_vectors()}};
      if (description.keep_stress)
      {
        prestrain = std::make_unique<HistoryTransfer<dim>>(disc->dof_handler,
                                                           disc->quadrature,
                                                           parameters.degree);
        fields.push_back(
          {&prestrain->field_dof_handler(), {&prestrain->field()}});
      }
      load_mesh_with_fields(disc->triangulation,
                            fields,
                            directory + "/mesh",
                            [this, &prestrain]()
                            {
                              disc->update_distance(*scene_);
                              disc->setup_dofs(*scene_);
                              if (prestrain)
                                prestrain->distribute_dofs();
                              attach(true);
                            });
    }
    if (disc->triangulation.n_global_active_cells()
        != record.count("mesh.cells"))
      throw InputError(source,
                       0,
                       "the mesh read back has "
                         + std::to_string(
                           disc->triangulation.n_global_active_cells())
                         + " cells, the record says "
                         + std::to_string(record.count("mesh.cells")));
    make_system(true);
    if (prestrain)
      prestrain->finish(model->points());
    restore(record);
    context.add_to_clock(record.number("stage.wall_time"));
    context.pcout << "sulcus: resumed from " << directory << " at step "
                  << record.count("stage.step") << ", t = " << t << ", "
                  << disc->triangulation.n_global_active_cells() << " cells"
                  << std::endl;
  }



  template class Stage<2>;
  template class Stage<3>;
} // namespace sulcus
