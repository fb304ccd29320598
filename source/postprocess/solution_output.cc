#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/elastic_response.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/output_schedule.h>
#include <sulcus/postprocess/postprocessor.h>

#include <fstream>

namespace sulcus
{
  /**
   * The solution for ParaView at the output times: the displacement and,
   * as cell averages over the quadrature points, det F, the growth
   * stretch, μ, the distance to the surface, the norm of the deviatoric
   * Cauchy stress, the MPI rank and the refinement level. One
   * solution-NNNNN.R.vtu per rank, solution-NNNNN.pvtu and the
   * solution.pvd record. On when `Output/Write solution`.
   */
  template <int dim>
  class SolutionOutput : public FileOutput<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      FileOutput<dim>::declare_flag(
        prm,
        "Write solution",
        "The displacement and the cell fields at the output times: "
        "solution-NNNNN.pvtu with one .vtu per rank, and solution.pvd.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_flag(prm, "Write solution");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow &) override;

    /** The schedule, and the times of the files the .pvd lists. */
    void
    save_state(CheckpointRecord  &record,
               const std::string &prefix) const override
    {
      FileOutput<dim>::save_state(record, prefix);
      std::vector<double> times;
      for (const auto &r : records)
        times.push_back(r.first);
      record.set(prefix + "record_times", times);
    }

    void
    load_state(const CheckpointRecord &record,
               const std::string      &prefix) override
    {
      FileOutput<dim>::load_state(record, prefix);
      records.clear();
      // File k is record k: every call of execute() writes one.
      for (const double t : record.numbers(prefix + "record_times"))
        records.emplace_back(t,
                             "solution-"
                               + Utilities::int_to_string(records.size(), 5)
                               + ".pvtu");
    }

  private:
    std::vector<std::pair<double, std::string>> records;
  };



  template <int dim>
  void
  SolutionOutput<dim>::execute(PostprocessAccess<dim> &access,
                               const StepInfo         &info,
                               StatisticsRow &)
  {
    TimerOutput::Scope         scope(access.timer, "output");
    const std::string          counter     = this->schedule.next_counter(info);
    const Discretisation<dim> &disc        = access.discretisation;
    const MaterialPoints<dim> &points      = access.model.points();
    const CorticalProfile     &profile     = access.model.profile();
    const TrilinosWrappers::MPI::Vector &u = access.ghosted_solution();
    // The growth at the time of the state (a failed step may have moved
    // the model on).
    GrowthLaw<dim> growth = access.model.growth();
    growth.set_time(info.t, profile);
    const double h = growth.current_thickness();

    const unsigned int nq = disc.quadrature.size();
    const unsigned int nc = disc.triangulation.n_active_cells();
    Vector<float> J(nc), s(nc), mu(nc), d(nc), stress(nc), rank(nc), level(nc);
    FEValues<dim> fe_values(disc.mapping,
                            disc.fe,
                            disc.quadrature,
                            update_gradients);
    const FEValuesExtractors::Vector disp(0);
    std::vector<Tensor<2, dim>>      grads(nq);
    MaterialResponse<dim>            response;
    const unsigned int rank_id = Utilities::MPI::this_mpi_process(disc.comm);
    for (const auto &cell : disc.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const unsigned int c = cell->active_cell_index();
        fe_values.reinit(cell);
        fe_values[disp].get_function_gradients(u, grads);
        for (unsigned int q = 0; q < nq; ++q)
        {
          const unsigned int      k    = points.index(c, q);
          const Tensor<2, dim>    F    = deformation_gradient(grads[q]);
          const auto             &gp   = points.geometry(k);
          const GrowthTensor<dim> G    = growth.growth_tensor(gp);
          const double            detF = determinant(F);
          J[c] += detF / nq;
          s[c] += G.stretch / nq;
          mu[c] += profile.shear_modulus(gp.distance, h) / nq;
          d[c] += gp.distance / nq;
          if (elastic_response(points, k, G, profile, h, F, false, response))
          {
            // Norm of the deviatoric Cauchy stress.
            const Tensor<2, dim> sigma = response.P * transpose(F) / detF;
            const Tensor<2, dim> dev
              = sigma - trace(sigma) / dim * unit_symmetric_tensor<dim>();
            stress[c] += dev.norm() / nq;
          }
        }
        rank[c]  = rank_id;
        level[c] = cell->level();
      }

    DataOut<dim> data_out;
    data_out.attach_dof_handler(disc.dof_handler);
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(u,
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
    data_out.build_patches(disc.mapping, disc.degree);
    // solution-NNNNN.R.vtu per rank and solution-NNNNN.pvtu (deal.II's
    // write_vtu_with_pvtu_record would put an underscore before the
    // counter, and the file names are a contract).
    const std::string stem = "solution-" + counter;
    const std::string dir  = access.output_directory + "/";
    {
      std::ofstream piece(dir + stem + "." + Utilities::int_to_string(rank_id)
                          + ".vtu");
      data_out.write_vtu(piece);
    }
    records.emplace_back(info.t, stem + ".pvtu");
    if (rank_id != 0)
      return;
    std::vector<std::string> pieces;
    for (unsigned int r = 0; r < Utilities::MPI::n_mpi_processes(disc.comm);
         ++r)
      pieces.push_back(stem + "." + Utilities::int_to_string(r) + ".vtu");
    std::ofstream pvtu(dir + stem + ".pvtu");
    data_out.write_pvtu_record(pvtu, pieces);
    std::ofstream pvd(dir + "solution.pvd");
    DataOutBase::write_pvd_record(pvd, records);
  }
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SolutionOutput,
                              "solution output",
                              "the solution and cell fields for ParaView.",
                              110)
