/**
 * sulcus-residual-speed: the internal force of the elastic growth term
 * (the residual an explicit step evaluates, no tangent) on the mesh of a
 * parameter file, by three cell loops on one state:
 *
 *   fevalues     Model::assemble() through FEValues (the path of the
 *                quasi-static solver's residuals);
 *   precomputed  a loop of this file over shape gradients and JxW stored
 *                once per mesh, with local indices into deal.II's
 *                distributed vector (written so that the compiler can
 *                vectorise its inner loops; no -march here);
 *   matrixfree   Model::assemble() matrix-free (MatrixFreeForce: deal.II
 *                MatrixFree / FEEvaluation, sum factorisation, vectorised
 *                over VectorizedArray<double>, whose width is what the
 *                deal.II build allows; the explicit runs' default).
 *
 *   sulcus-residual-speed [--passes N] [--repeats R] FILE.prm
 *
 * All three evaluate the same neo-Hookean growth law (elastic_response())
 * at the same points; each time covers a whole pass from the owned
 * displacement vector to the owned residual (ghost exchange included).
 * Prints, per method, the median over R repeats of the time per pass (N
 * passes each), the time per cell and the quadrature-point updates per
 * second, and the largest difference of its residual to that of FEValues
 * relative to the residual's largest entry. One line of CSV per method on
 * standard output after the header line "method,...".
 */

#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/model/elastic_response.h>
#include <sulcus/model/model.h>
#include <sulcus/simulator/problem_parameters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace dealii;
using namespace sulcus;

namespace
{
  constexpr int dim = 3;

  /**
   * The elastic force by a cell loop over shape gradients and JxW stored
   * once per mesh (copied from FEValues), gathering from and scattering
   * to deal.II's distributed vector through the constraint lines in local
   * indices: no mapping work, no Trilinos index look-up per step, the
   * arithmetic of FEValues in the same order (its residual is that of
   * FEValues to the last bit).
   */
  class PrecomputedForce
  {
  public:
    PrecomputedForce(const Discretisation<dim> &disc, const Model<dim> &model)
        : model(model)
        , n_q(disc.quadrature.size())
        , n_dofs(disc.fe.n_dofs_per_cell())
        , n_base(disc.fe.base_element(0).n_dofs_per_cell())
    {
      std::vector<unsigned int> first_of(n_base, n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
      {
        component.push_back(disc.fe.system_to_component_index(i).first);
        base.push_back(disc.fe.system_to_component_index(i).second);
        first_of[base[i]] = std::min(first_of[base[i]], i);
      }
      const auto partitioner
        = std::make_shared<Utilities::MPI::Partitioner>(disc.owned_dofs,
                                                        disc.relevant_dofs,
                                                        disc.comm);
      state.reinit(partitioner);
      force.reinit(partitioner);
      FEValues<dim>     fe_values(disc.mapping,
                              disc.fe,
                              disc.quadrature,
                              update_gradients | update_JxW_values);
      const std::size_t cells
        = disc.triangulation.n_locally_owned_active_cells();
      grads.reserve(cells * n_q * n_base);
      JxW.reserve(cells * n_q);
      index.reserve(cells * n_dofs);
      line.reserve(cells * n_dofs);
      first_point.reserve(cells);
      std::vector<types::global_dof_index>   dofs(n_dofs);
      std::map<types::global_dof_index, int> line_number;
      line_begin.push_back(0);
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          first_point.push_back(
            model.points().index(cell->active_cell_index(), 0));
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < n_q; ++q)
          {
            for (unsigned int b = 0; b < n_base; ++b)
              grads.push_back(fe_values.shape_grad_component(
                first_of[b], q, component[first_of[b]]));
            JxW.push_back(fe_values.JxW(q));
          }
          cell->get_dof_indices(dofs);
          for (const auto g : dofs)
          {
            index.push_back(partitioner->global_to_local(g));
            if (!disc.constraints.is_constrained(g))
            {
              line.push_back(-1);
              continue;
            }
            auto known = line_number.find(g);
            if (known == line_number.end())
            {
              known = line_number.emplace(g, line_begin.size() - 1).first;
              for (const auto &e : *disc.constraints.get_constraint_entries(g))
                entries.emplace_back(partitioner->global_to_local(e.first),
                                     e.second);
              line_begin.push_back(entries.size());
            }
            line.push_back(known->second);
          }
        }
    }

    void
    apply(const TrilinosWrappers::MPI::Vector &u,
          TrilinosWrappers::MPI::Vector       &residual)
    {
      std::copy(u.begin(), u.end(), state.begin());
      state.update_ghost_values();
      force                         = 0.;
      const double                h = model.growth().current_thickness();
      std::vector<Tensor<2, dim>> grad_u(n_q);
      std::vector<double>         local(n_dofs);
      MaterialResponse<dim>       response;
      for (unsigned int c = 0; c < first_point.size(); ++c)
      {
        const unsigned int   *ix = &index[std::size_t(c) * n_dofs];
        const Tensor<1, dim> *g  = &grads[std::size_t(c) * n_q * n_base];
        for (auto &G : grad_u)
          G = 0.;
        for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const double value = state.local_element(ix[i]);
          for (unsigned int q = 0; q < n_q; ++q)
            grad_u[q][component[i]] += value * g[q * n_base + base[i]];
        }
        std::fill(local.begin(), local.end(), 0.);
        for (unsigned int q = 0; q < n_q; ++q)
        {
          const unsigned int k = first_point[c] + q;
          AssertThrow(elastic_response(model.points(),
                                       k,
                                       model.points().growth(k),
                                       model.profile(),
                                       h,
                                       deformation_gradient(grad_u[q]),
                                       false,
                                       response),
                      ExcMessage("det A <= 0 in the benchmark state"));
          const double w = JxW[std::size_t(c) * n_q + q];
          for (unsigned int i = 0; i < n_dofs; ++i)
            local[i]
              += (response.P[component[i]] * g[q * n_base + base[i]]) * w;
        }
        const int *l = &line[std::size_t(c) * n_dofs];
        for (unsigned int i = 0; i < n_dofs; ++i)
          if (l[i] < 0)
            force.local_element(ix[i]) += local[i];
          else
            for (unsigned int e = line_begin[l[i]]; e < line_begin[l[i] + 1];
                 ++e)
              force.local_element(entries[e].first)
                += local[i] * entries[e].second;
      }
      force.compress(VectorOperation::add);
      std::copy(force.begin(), force.end(), residual.begin());
    }

    std::size_t
    memory_per_cell() const
    {
      return (index.capacity() * sizeof(unsigned int)
              + line.capacity() * sizeof(int)
              + grads.capacity() * sizeof(Tensor<1, dim>)
              + JxW.capacity() * sizeof(double)
              + first_point.capacity() * sizeof(unsigned int)
              + entries.capacity() * sizeof(entries[0]))
             / std::max<std::size_t>(1, first_point.size());
    }

  private:
    const Model<dim>                            &model;
    const unsigned int                           n_q, n_dofs, n_base;
    std::vector<unsigned int>                    component, base;
    std::vector<unsigned int>                    first_point, index;
    std::vector<int>                             line;
    std::vector<unsigned int>                    line_begin;
    std::vector<std::pair<unsigned int, double>> entries;
    std::vector<Tensor<1, dim>>                  grads;
    std::vector<double>                          JxW;
    LinearAlgebra::distributed::Vector<double>   state, force;
  };

  double
  median(std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
  {
    unsigned int passes = 20, repeats = 5;
    std::string  file;
    for (int a = 1; a < argc; ++a)
    {
      const std::string arg = argv[a];
      if (arg == "--passes" && a + 1 < argc)
        passes = std::stoi(argv[++a]);
      else if (arg == "--repeats" && a + 1 < argc)
        repeats = std::stoi(argv[++a]);
      else
        file = arg;
    }
    AssertThrow(!file.empty(),
                ExcMessage("usage: sulcus-residual-speed [--passes N] "
                           "[--repeats R] FILE.prm"));
    ParameterHandler prm;
    ProblemParameters::declare_parameters(prm);
    ParameterReader(prm).read_file(file);
    ProblemParameters parameters;
    parameters.parse_parameters(prm);

    std::ostringstream  silent;
    TimerOutput         timer(MPI_COMM_WORLD,
                      silent,
                      TimerOutput::never,
                      TimerOutput::wall_times);
    Discretisation<dim> disc(MPI_COMM_WORLD, parameters.degree);
    auto                scene = Scene<dim>::create(prm);
    Model<dim>          model(prm, parameters.profile, *scene, timer);
    scene->create_coarse_mesh(disc.triangulation);
    parameters.initial_refinement.apply(disc.triangulation,
                                        *scene,
                                        parameters.profile.thickness(0.));
    disc.update_distance(*scene);
    disc.setup_dofs(*scene);
    model.initialize(disc);
    model.reinit();
    model.set_time(0.3, 0.);

    // A smooth state with strains of a few per cent.
    TrilinosWrappers::MPI::Vector u;
    disc.reinit_owned(u);
    {
      std::map<types::global_dof_index, Point<dim>> support;
      DoFTools::map_dofs_to_support_points(disc.mapping,
                                           disc.dof_handler,
                                           support);
      for (const auto i : disc.owned_dofs)
      {
        const Point<dim> &x = support.at(i);
        u(i)                = 0.02 * std::sin(3. * x[0] + 2. * x[1] + i % dim)
               * std::cos(4. * x[2] - x[0]);
      }
      u.compress(VectorOperation::insert);
      disc.constraints.distribute(u);
    }

    const unsigned int cells  = disc.triangulation.n_global_active_cells();
    const unsigned int points = cells * disc.quadrature.size();
    TrilinosWrappers::MPI::Vector reference, r;
    disc.reinit_owned(reference);
    disc.reinit_owned(r);
    model.use_matrix_free(false);
    model.assemble(u, reference, nullptr);
    const double scale = reference.linfty_norm();

    PrecomputedForce precomputed(disc, model);
    const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    std::ostringstream out;
    out << "# " << file << ": " << cells << " cells, "
        << disc.dof_handler.n_dofs() << " DoFs, "
        << Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
        << " ranks, VectorizedArray<double> width "
        << VectorizedArray<double>::size() << ", " << passes << " passes x "
        << repeats << " repeats\n"
        << "method,seconds_per_pass,microseconds_per_cell,"
           "point_updates_per_second,relative_difference,"
           "extra_bytes_per_cell\n";
    for (const std::string method : {"fevalues", "precomputed", "matrixfree"})
    {
      const auto pass = [&]()
      {
        if (method == "precomputed")
          precomputed.apply(u, r);
        else
          model.assemble(u, r, nullptr);
      };
      model.use_matrix_free(method == "matrixfree");
      pass(); // set-up (the matrix-free data are built at the first pass)
      std::vector<double> times;
      for (unsigned int k = 0; k < repeats; ++k)
      {
        MPI_Barrier(MPI_COMM_WORLD);
        const auto start = std::chrono::steady_clock::now();
        for (unsigned int p = 0; p < passes; ++p)
          pass();
        MPI_Barrier(MPI_COMM_WORLD);
        times.push_back(std::chrono::duration<double>(
                          std::chrono::steady_clock::now() - start)
                          .count()
                        / passes);
      }
      const double t = median(times);
      r -= reference;
      const std::size_t bytes
        = method == "matrixfree"    ? model.matrix_free_memory_per_cell()
          : method == "precomputed" ? precomputed.memory_per_cell()
                                    : 0;
      out << method << ',' << std::setprecision(4) << t << ','
          << 1e6 * t / cells << ',' << std::setprecision(4) << points / t << ','
          << std::setprecision(3) << r.linfty_norm() / scale << ',' << bytes
          << '\n';
    }
    if (root)
      std::cout << out.str() << std::flush;
  }
  catch (const std::exception &e)
  {
    std::cerr << "sulcus-residual-speed: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
