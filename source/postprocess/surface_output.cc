#include <deal.II/base/mpi.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/output_schedule.h>
#include <sulcus/postprocess/postprocessor.h>
#include <sulcus/postprocess/surface_measures.h>

#include <iomanip>
#include <sstream>

namespace sulcus
{
  /**
   * The deformed outer surface at the output times: surface-NNNNN.vtu (2D
   * polyline) or .ply (3D triangles), surface-final.* at the end and, in
   * 2D, surface-final.png drawn by gnuplot. On when `Output/Write surface`.
   */
  template <int dim>
  class SurfaceOutput : public FileOutput<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      FileOutput<dim>::declare_flag(
        prm,
        "Write surface",
        "The deformed outer surface at the output times: "
        "surface-NNNNN.vtu (2D) or .ply (3D) and surface-final.*.");
      FileOutput<dim>::declare_flag(
        prm,
        "Write PNG",
        "2D: draw the final outline to surface-final.png with gnuplot "
        "(skipped with a note if gnuplot is absent).");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_flag(prm, "Write surface");
      prm.enter_subsection("Output");
      png = prm.get_bool("Write PNG");
      prm.leave_subsection();
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow &) override
    {
      TimerOutput::Scope scope(access.timer, "output");
      const std::string  counter = this->schedule.next_counter(info);
      const auto        &surface = access.surface();
      // Fields of the terms at the surface vertices (collective).
      typename DeformedSurface<dim>::Fields fields;
      for (const auto &term : access.model.terms())
        for (const auto &name : term->surface_fields())
        {
          const auto by_key = term->surface_field(name);
          fields.emplace_back(name, std::vector<double>(surface.points.size()));
          for (unsigned int i = 0; i < surface.points.size(); ++i)
          {
            const auto value = by_key.find(surface.keys[i]);
            if (value != by_key.end())
              fields.back().second[i] = value->second;
          }
        }
      if (Utilities::MPI::this_mpi_process(access.discretisation.comm) != 0)
        return;
      const std::string stem = access.output_directory + "/surface-";
      const std::string ext  = dim == 2 ? ".vtu" : ".ply";
      surface.write(stem + counter + ext, fields);
      if (!info.final)
        return;
      surface.write(stem + "final" + ext, fields);
      if (dim == 2 && png)
      {
        // A later stage runs its own clock from t = 0: the title names
        // the stage, so that its picture is not read as the run's t.
        std::ostringstream title;
        if (info.stage > 0)
          title << "stage " << info.stage + 1 << ",  ";
        title << "t = " << info.t << ",  GI = " << std::setprecision(4)
              << gyrification_index(surface, access.scene);
        if (!surface.write_png(stem + "final.png", title.str()))
          access.pcout << "note: gnuplot not found, no PNG written"
                       << std::endl;
      }
    }

  private:
    bool png = true;
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SurfaceOutput,
                              "surface output",
                              "the deformed outer surface as a file.",
                              100)
