#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/elastic_response.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/output_schedule.h>
#include <sulcus/postprocess/postprocessor.h>

#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace sulcus
{
  /**
   * The solution for ParaView at the output times: the displacement and,
   * as cell averages over the quadrature points, det F, the growth
   * stretch, μ, the distance to the surface, the norm of the deviatoric
   * Cauchy stress, the MPI rank and the refinement level. On when
   * `Output/Write solution`, in one of two formats (`Output/Solution
   * format`):
   *
   * - vtu: solution-NNNNN.G.vtu for each of at most `Output/Grouped files`
   *   groups of ranks (each group writes one file together, with MPI I/O;
   *   with no more ranks than groups that is one file per rank, G the
   *   rank), solution-NNNNN.pvtu and the solution.pvd record;
   * - hdf5: solution-NNNNN.h5 with the mesh and the fields of the step,
   *   written by all ranks together (parallel HDF5), and solution.xdmf,
   *   which lists every step for ParaView's or VisIt's XDMF reader. The
   *   vertices of each cell are kept apart, so that the cell fields stay
   *   constant per cell as in the VTU files.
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
        "The displacement and the cell fields at the output times, in the "
        "Solution format.");
      prm.enter_subsection("Output");
      prm.declare_entry("Solution format",
                        "vtu",
                        Patterns::Selection("vtu|hdf5"),
                        "vtu: solution-NNNNN.pvtu with its .vtu pieces and "
                        "solution.pvd; hdf5: solution-NNNNN.h5 per output "
                        "step and solution.xdmf.");
      prm.declare_entry("Grouped files",
                        "16",
                        Patterns::Integer(0),
                        "VTU: write each output step into at most this many "
                        ".vtu files, each by a group of ranks together (MPI "
                        "I/O); 0: one file per rank.");
      prm.leave_subsection();
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_flag(prm, "Write solution");
      prm.enter_subsection("Output");
      hdf5   = prm.get("Solution format") == "hdf5";
      groups = prm.get_integer("Grouped files");
      prm.leave_subsection();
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
      // XDMFEntry is serialisable; its text archive is one line once the
      // line breaks are spaces (its strings hold none).
      std::ostringstream text;
      {
        boost::archive::text_oarchive archive(text);
        archive << xdmf_entries;
      }
      std::string line = text.str();
      std::replace(line.begin(), line.end(), '\n', ' ');
      record.set_text(prefix + "xdmf_entries", line);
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
      std::istringstream            text(record.text(prefix + "xdmf_entries"));
      boost::archive::text_iarchive archive(text);
      archive >> xdmf_entries;
    }

  private:
    /** solution-NNNNN.G.vtu, .pvtu and solution.pvd. */
    void
    write_vtu(const DataOut<dim> &data_out,
              const std::string  &stem,
              const std::string  &directory,
              MPI_Comm            comm,
              const StepInfo     &info);

    /** solution-NNNNN.h5 and solution.xdmf. */
    void
    write_hdf5(const DataOut<dim> &data_out,
               const std::string  &stem,
               const std::string  &directory,
               MPI_Comm            comm,
               const StepInfo     &info);

    bool                                        hdf5   = false;
    unsigned int                                groups = 16;
    std::vector<std::pair<double, std::string>> records;
    std::vector<XDMFEntry>                      xdmf_entries;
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
    const std::string stem = "solution-" + counter;
    const std::string dir  = access.output_directory + "/";
    if (hdf5)
      write_hdf5(data_out, stem, dir, disc.comm, info);
    else
      write_vtu(data_out, stem, dir, disc.comm, info);
  }



  template <int dim>
  void
  SolutionOutput<dim>::write_vtu(const DataOut<dim> &data_out,
                                 const std::string  &stem,
                                 const std::string  &dir,
                                 const MPI_Comm      comm,
                                 const StepInfo     &info)
  {
    // solution-NNNNN.G.vtu per group of ranks and solution-NNNNN.pvtu
    // (deal.II's write_vtu_with_pvtu_record would put an underscore before
    // the counter, and the file names are a contract).
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_files
      = groups == 0 ? n_ranks : std::min(groups, n_ranks);
    const unsigned int per_file = (n_ranks + n_files - 1) / n_files;
    const unsigned int group    = rank / per_file;
    const std::string  piece
      = stem + "." + Utilities::int_to_string(group) + ".vtu";
    if (per_file == 1)
    {
      std::ofstream out(dir + piece);
      data_out.write_vtu(out);
    }
    else
    {
      MPI_Comm group_comm;
      MPI_Comm_split(comm, group, rank, &group_comm);
      data_out.write_vtu_in_parallel(dir + piece, group_comm);
      MPI_Comm_free(&group_comm);
    }
    records.emplace_back(info.t, stem + ".pvtu");
    if (rank != 0)
      return;
    std::vector<std::string> pieces;
    for (unsigned int g = 0; g * per_file < n_ranks; ++g)
      pieces.push_back(stem + "." + Utilities::int_to_string(g) + ".vtu");
    std::ofstream pvtu(dir + stem + ".pvtu");
    data_out.write_pvtu_record(pvtu, pieces);
    std::ofstream pvd(dir + "solution.pvd");
    DataOutBase::write_pvd_record(pvd, records);
  }



  template <int dim>
  void
  SolutionOutput<dim>::write_hdf5(const DataOut<dim> &data_out,
                                  const std::string  &stem,
                                  const std::string  &dir,
                                  const MPI_Comm      comm,
                                  const StepInfo     &info)
  {
    DataOutBase::DataOutFilter filter(
      DataOutBase::DataOutFilterFlags(/*filter_duplicate_vertices=*/false,
                                      /*xdmf_hdf5_output=*/true));
    data_out.write_filtered_data(filter);
    data_out.write_hdf5_parallel(filter, dir + stem + ".h5", comm);
    // The XDMF file names the .h5 files relative to itself.
    xdmf_entries.push_back(
      data_out.create_xdmf_entry(filter, stem + ".h5", info.t, comm));
    data_out.write_xdmf_file(xdmf_entries, dir + "solution.xdmf", comm);
  }
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SolutionOutput,
                              "solution output",
                              "the solution and cell fields for ParaView.",
                              110)
