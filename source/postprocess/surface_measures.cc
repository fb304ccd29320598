#include <deal.II/base/mpi.h>

#include <sulcus/geometry/scene.h>
#include <sulcus/model/discretisation.h>
#include <sulcus/postprocess/postprocessor.h>
#include <sulcus/postprocess/surface_measures.h>

namespace sulcus
{
  template <int dim>
  double
  gyrification_index(const DeformedSurface<dim> &surface,
                     const Scene<dim>           &scene)
  {
    const double measure = surface.measure();
    if (const auto plane = scene.symmetry_plane())
      return 2. * measure
             / surface.mirrored_convex_hull_measure(plane->axis,
                                                    plane->position);
    return (scene.has_closed_surface() ? 1. : 2.) * measure
           / surface.convex_hull_measure();
  }



  /**
   * The measure of the deformed outer surface (perimeter in 2D, area in
   * 3D) and its gyrification index: columns `surface_measure` and
   * `gyrification_index`.
   */
  template <int dim>
  class SurfaceMeasures : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm, "Surface measures", "the surface measure and GI");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Surface measures");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo &,
            StatisticsRow &row) override
    {
      TimerOutput::Scope scope(access.timer, "statistics");
      const MPI_Comm     comm    = access.discretisation.comm;
      const auto        &surface = access.surface();
      double             measure = 0., gi = 0.;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        measure = surface.measure();
        gi      = gyrification_index(surface, access.scene);
      }
      row["surface_measure"]    = Utilities::MPI::broadcast(comm, measure, 0);
      row["gyrification_index"] = Utilities::MPI::broadcast(comm, gi, 0);
    }
  };



  template double
  gyrification_index(const DeformedSurface<2> &, const Scene<2> &);
  template double
  gyrification_index(const DeformedSurface<3> &, const Scene<3> &);
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SurfaceMeasures,
                              "surface measures",
                              "the deformed surface's measure and GI.",
                              20)
