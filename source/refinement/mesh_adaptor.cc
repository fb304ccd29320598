#include <deal.II/base/mpi.h>

#include <sulcus/base/record_file.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/refinement/mesh_adaptor.h>
#include <sulcus/refinement/refinement_indicators.h>
#include <sulcus/refinement/solution_transfer.h>
#include <sulcus/refinement/transfer_guard.h>
#include <sulcus/solver/time_integrator.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sulcus
{
  template <int dim>
  MeshAdaptor<dim>::MeshAdaptor(const RefinementParameters &parameters,
                                const unsigned int          minimum_level,
                                Discretisation<dim>        &discretisation,
                                Model<dim>                 &model,
                                TimeIntegrator<dim>        &integrator,
                                std::function<void()>       rebuild,
                                const std::string          &output_directory,
                                TimerOutput                &timer,
                                const ConditionalOStream   &pcout,
                                const bool                  resumed)
      : prm(parameters)
      , disc(discretisation)
      , model(model)
      , integrator(integrator)
      , rebuild(std::move(rebuild))
      , timer(timer)
      , pcout(pcout)
      , strategy(std::make_unique<RefinementStrategy<dim>>(
          parameters,
          parameters.minimum_level < 0 ? minimum_level
                                       : parameters.minimum_level))
  {
    if (Utilities::MPI::this_mpi_process(disc.comm) == 0)
      open_record_file(log,
                       output_directory + "/adaptation.csv",
                       "t,cells_before,cells_after,dofs_before,dofs_after,"
                       "energy_before,energy_transferred,energy_equilibrated,"
                       "newton_iterations,min_cells_across_h",
                       resumed);
  }



  template <int dim>
  void
  MeshAdaptor<dim>::adapt_initial_mesh()
  {
    if (!prm.adapt_initial_mesh)
      return;
    for (unsigned int k = 0; k <= prm.maximum_level && adapt(0., true, 0.); ++k)
      ;
    if (prm.layer)
    {
      const double h      = model.profile().thickness(0.);
      const double across = min_cells_across(disc.triangulation,
                                             disc.distance,
                                             h,
                                             prm.layer_depth * h);
      if (across < prm.cells_across)
        pcout << "note: the maximum level " << prm.maximum_level
              << " stops the layer criterion at " << std::setprecision(3)
              << across << " cells across h(0) instead of " << prm.cells_across
              << std::endl;
    }
  }



  template <int dim>
  void
  MeshAdaptor<dim>::step_accepted(const double t,
                                  const bool   last,
                                  const double energy)
  {
    ++steps_since;
    if (!last && steps_since >= prm.interval && integrator.may_adapt())
    {
      adapt(t, false, energy);
      steps_since = 0;
    }
  }



  template <int dim>
  bool
  MeshAdaptor<dim>::adapt(const double t,
                          const bool   initial,
                          const double before)
  {
    using Demand       = typename RefinementStrategy<dim>::Demand;
    auto        &tria  = disc.triangulation;
    const double h     = model.profile().thickness(t);
    const auto   cells = tria.n_global_active_cells();
    const auto   dofs  = disc.dof_handler.n_dofs();

    TrilinosWrappers::MPI::Vector ghosted;
    disc.reinit_ghosted(ghosted);
    ghosted = integrator.solution();
    std::vector<Demand> demands;
    {
      TimerOutput::Scope scope(timer, "refinement indicators");
      Vector<float>      nearest, depth;
      if (initial || prm.layer || prm.sulcus)
        layer_geometry(tria, disc.distance, nearest, depth);
      if (initial || prm.layer)
      {
        demands.push_back(strategy->layer_demand(tria, nearest, depth, h));
        // The initial mesh is what the user asked for: only add cells.
        if (initial)
          for (auto &d : demands.back())
            d = std::max<signed char>(d, 0);
      }
      if (!initial && prm.sulcus)
        demands.push_back(
          strategy->compression_demand(tria,
                                       elastic_compression(disc.mapping,
                                                           disc.dof_handler,
                                                           ghosted,
                                                           disc.quadrature,
                                                           model.points()),
                                       nearest,
                                       h));
      if (!initial && prm.kelly)
        demands.push_back(
          strategy->estimate_demand(tria,
                                    kelly_indicator(disc.mapping,
                                                    disc.dof_handler,
                                                    ghosted,
                                                    disc.distance,
                                                    model.profile(),
                                                    h)));
    }
    TransferGuard<dim> guard(disc.mapping,
                             disc.dof_handler,
                             disc.quadrature,
                             ghosted);
    using Veto = typename RefinementStrategy<dim>::Veto;
    const auto may_refine
      = [&guard](const auto &cell) { return guard.may_refine(cell); };
    const auto may_coarsen
      = [&guard](const auto &cell) { return guard.may_coarsen(cell); };
    if (strategy->mark(tria,
                       demands,
                       initial ? Veto() : Veto(may_refine),
                       initial ? Veto() : Veto(may_coarsen))
        == 0)
      return false;

    {
      TimerOutput::Scope                   scope(timer, "adapt mesh");
      HistoryTransfer<dim>                 history(disc.dof_handler,
                                   disc.quadrature,
                                   disc.degree,
                                   model.points());
      const auto                           state = integrator.state_vectors();
      std::vector<TransferredVectors<dim>> fields
        = {{&disc.dof_handler, state}};
      if (history.active())
        fields.push_back({&history.field_dof_handler(), {&history.field()}});
      refine_with_transfer(tria,
                           fields,
                           [&]()
                           {
                             history.distribute_dofs();
                             rebuild();
                           });
      history.finish(model.points());
      for (auto *v : state)
        disc.constraints.distribute(*v);
    }

    // The transferred state on the new mesh, then the same t re-solved from
    // it: the two energy changes are the interpolation error and what the
    // new cells resolve (doc/adaptivity.md: no jump beyond the
    // discretisation error).
    Reequilibration q;
    if (initial)
    {
      model.set_time(t, 0.);
      TrilinosWrappers::MPI::Vector residual;
      disc.reinit_owned(residual);
      q.transferred_energy
        = model.assemble(integrator.solution(), residual, nullptr).energy;
      q.equilibrated_energy = q.transferred_energy;
    }
    else
    {
      q = integrator.reequilibrate(t);
      if (!q.failure.empty())
        pcout << "note: re-equilibration after adaptation at t = " << t
              << " failed (" << q.failure
              << "); growth continues from the transferred state" << std::endl;
    }

    const double across
      = min_cells_across(tria, disc.distance, h, prm.layer_depth * h);
    const auto relative = [&](const double e)
    { return std::abs(before) > 0. ? (e - before) / std::abs(before) : 0.; };
    std::ostringstream line;
    line << "adapt at t=" << std::setprecision(4) << t << ": cells " << cells
         << " -> " << tria.n_global_active_cells() << ", dofs " << dofs
         << " -> " << disc.dof_handler.n_dofs() << ", cells across h "
         << std::setprecision(3) << across;
    if (!initial)
      line << ", energy " << std::setprecision(8) << before << " -> "
           << q.transferred_energy << " (transfer, " << std::setprecision(2)
           << relative(q.transferred_energy) << ") -> " << std::setprecision(8)
           << q.equilibrated_energy << " (re-equilibrated, "
           << std::setprecision(2) << relative(q.equilibrated_energy)
           << ", newton " << q.newton_iterations << ")";
    pcout << line.str() << std::endl;
    if (log.is_open())
      log << std::setprecision(10) << t << ',' << cells << ','
          << tria.n_global_active_cells() << ',' << dofs << ','
          << disc.dof_handler.n_dofs() << ',' << before << ','
          << q.transferred_energy << ',' << q.equilibrated_energy << ','
          << q.newton_iterations << ',' << across << std::endl;
    return true;
  }



  template <int dim>
  void
  MeshAdaptor<dim>::save_state(CheckpointRecord &record) const
  {
    record.set("adaptor.steps_since", steps_since);
  }



  template <int dim>
  void
  MeshAdaptor<dim>::load_state(const CheckpointRecord &record)
  {
    steps_since = record.count("adaptor.steps_since");
  }



  template class MeshAdaptor<2>;
  template class MeshAdaptor<3>;
} // namespace sulcus
