// sulcus-morph diskmap: the disk map of a surface, its distortion and its
// outputs.

#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/morph/landmark_map.h>
#include <sulcus/morph/vertex_field_output.h>

#include "disk_command_tools.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;
    using namespace disk_command_tools;

    void
    write_histograms(const std::string    &prefix,
                     const DiskDistortion &d,
                     const std::string    &title)
    {
      const Histogram angle = make_histogram(d.angle_error_deg, {}, 0, 30, 60);
      const Histogram area  = make_histogram(d.log_area_ratio, {}, -3, 3, 120);
      write_histogram_csv(angle, prefix + "-angle.csv");
      write_histogram_csv(area, prefix + "-area.csv");
      const bool plotted = plot_histograms_png({{"angle distortion", angle}},
                                               "|angle error| (degrees)",
                                               title,
                                               prefix + "-angle.png")
                           && plot_histograms_png({{"area distortion", area}},
                                                  "log(area ratio)",
                                                  title,
                                                  prefix + "-area.png");
      if (!plotted)
        std::cerr << "sulcus-morph: warning: gnuplot is not installed or "
                     "failed, no histogram PNG written"
                  << std::endl;
    }

    /**
     * For a planar input whose boundary lies on the unit circle, the
     * conformal map to the disk is a disk automorphism: the largest distance
     * between the map and the best-fitting automorphism of the input
     * positions measures the map's error (negative when not applicable).
     */
    double
    planar_disk_residual(const TriangleMesh &mesh, const PlanarMap &z)
    {
      const auto box = mesh.bounding_box();
      if (box.second[2] - box.first[2] > 1e-12)
        return -1;
      std::vector<LandmarkTarget> targets;
      for (unsigned int v = 0; v < mesh.n_vertices(); ++v)
      {
        const Complex input(mesh.vertex(v)[0], mesh.vertex(v)[1]);
        if (mesh.on_boundary(v) && std::abs(std::abs(input) - 1) > 1e-9)
          return -1;
        targets.push_back({v, input});
      }
      const DiskAutomorphism m     = fit_disk_automorphism(z, targets);
      double                 worst = 0;
      for (const auto &t : targets)
        worst = std::max(worst, std::abs(m(z[t.vertex]) - t.target));
      return worst;
    }
  } // namespace



  int
  diskmap_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         disk_flags(),
                         disk_options({"--out", "--png", "--histograms"}));
    cl.expect_positional(
      1,
      "sulcus-morph diskmap IN [--out OUT.(vtu|ply|csv|off)] "
      "[--png PIC.png] [--histograms PREFIX] [--map "
      "fast|harmonic|tutte] [--no-area-correction] [--cut "
      "auto|none|AXIS:min|max:F]");
    const std::string file = cl.positional()[0];
    MappedSurface     m    = map_surface(cl, file);
    write_disk_outputs(cl, m.analysed, m.map.z, m.distortion, {}, {});
    if (cl.has("--histograms"))
      write_histograms(cl.value("--histograms", ""),
                       m.distortion,
                       file.substr(file.find_last_of('/') + 1));

    JsonObject j = mesh_summary(*m.analysed.mesh);
    j.add("repairs", m.prepared.notes)
      .add("map", cl.value("--map", "fast"))
      .add("area_correction", !cl.has("--no-area-correction"));
    j.merge(distortion_summary(m.map, m.distortion));
    const double residual = planar_disk_residual(*m.analysed.mesh, m.map.z);
    if (residual >= 0)
      j.add("planar_disk_mobius_residual", residual);
    add_timings(cl, m.analysed.seconds, j);
    report(cl, j);
    return fold_exit_code(file, m.distortion.flips);
  }
} // namespace sulcus
