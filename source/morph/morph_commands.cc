#include <sulcus/base/command_line.h>
#include <sulcus/base/input_error.h>
#include <sulcus/base/json_writer.h>
#include <sulcus/morph/analytic_surface.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/curvature.h>
#include <sulcus/morph/curvature_accuracy.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/disk_topology.h>
#include <sulcus/morph/geodesic_depth.h>
#include <sulcus/morph/local_gyrification.h>
#include <sulcus/morph/morph_commands.h>
#include <sulcus/morph/surface_render.h>
#include <sulcus/morph/surface_statistics.h>
#include <sulcus/morph/vertex_field_output.h>
#include <sulcus/surface/triangle_mesh.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;

    /** Bin range and count for a field: [-1, 1] in 0.01 bins for SI, H~. */
    std::pair<double, double>
    field_range(const std::string &field, const std::vector<double> &values)
    {
      if (field == "SI" || field == "Hrescaled")
        return {-1., 1.};
      return {quantile(values, 0.005), quantile(values, 0.995)};
    }

    Histogram
    histogram_of(const CommandLine     &cl,
                 const AnalysedSurface &s,
                 const std::string     &field)
    {
      const auto &values      = field_values(s, field);
      const auto [lo, hi]     = field_range(field, values);
      const unsigned int bins = cl.integer("--bins", 200, 2, 100000);
      return make_histogram(values, s.weights, lo, hi, bins);
    }

    // ---------------------------------------------------------------- commands

    int
    curvature_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(args,
                           surface_flags,
                           with(surface_options, {"--out", "--png", "--view"}));
      const std::string usage = "sulcus-morph curvature IN [--out "
                                "OUT.(vtu|ply|csv)] [--png PICTURE.png] "
                                "[--method jet2|jet3|cotangent] [--rings K]";
      cl.expect_positional(1, usage);
      AnalysedSurface s = analyse(cl, cl.positional()[0]);

      if (cl.has("--out"))
      {
        VertexFields f;
        f.scalars = {{"H", &s.curvature.mean},
                     {"K", &s.curvature.gauss},
                     {"k1", &s.curvature.k1},
                     {"k2", &s.curvature.k2},
                     {"SI", &s.shape_index},
                     {"curvedness", &s.curvedness},
                     {"H_rescaled", &s.rescaled}};
        if (!s.curvature.direction1.empty())
          f.vectors = {{"direction1", &s.curvature.direction1},
                       {"direction2", &s.curvature.direction2}};
        write_vertex_fields(*s.mesh, f, cl.value("--out", ""));
      }
      if (cl.has("--png"))
      {
        RenderOptions r;
        r.view = cl.value("--view", r.view);
        render_surface_png(*s.mesh, s.shape_index, r, cl.value("--png", ""));
      }

      JsonObject j = mesh_summary(*s.mesh);
      j.add("curvature", curvature_summary(s));
      add_timings(cl, s.seconds, j);
      report(cl, j);
      return 0;
    }

    int
    histogram_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(args,
                           surface_flags,
                           with(surface_options,
                                {"--field", "--bins", "--out", "--png"}));
      cl.expect_positional(1,
                           "sulcus-morph histogram IN --field "
                           "SI|H|Hrescaled [--bins N] [--out hist.csv] "
                           "[--png hist.png]");
      if (!cl.has("--field"))
        throw InputError("<command line>",
                         0,
                         "histogram needs --field SI|H|Hrescaled|K|curvedness");
      const std::string field = cl.value("--field", "");
      AnalysedSurface   s     = analyse(cl, cl.positional()[0]);
      const Histogram   h     = histogram_of(cl, s, field);
      if (cl.has("--out"))
        write_histogram_csv(h, cl.value("--out", ""));
      if (cl.has("--png"))
      {
        std::vector<std::pair<std::string, Histogram>> curves = {{field, h}};
        if (field == "Hrescaled")
          curves = {
            {"H~, clip " + s.clip.to_string(), h},
            {"H~, no clip",
             make_histogram(
               s.rescaled_unclipped, s.weights, h.lo, h.hi, h.count.size())}};
        const std::string &in    = cl.positional()[0];
        const std::string  title = in.substr(in.find_last_of('/') + 1);
        if (!plot_histograms_png(curves, field, title, cl.value("--png", "")))
          std::cerr
            << "sulcus-morph: warning: gnuplot is not installed or failed, "
               "no PNG written"
            << std::endl;
      }
      JsonObject j;
      j.add("field", field)
        .add("bins", unsigned(h.count.size()))
        .add("lo", h.lo)
        .add("hi", h.hi)
        .add("mode", h.mode())
        .add("peaks", h.peaks(2, 5));
      add_timings(cl, s.seconds, j);
      report(cl, j);
      return 0;
    }

    /**
     * The highest peak of an H~ histogram away from its end bins: clipping
     * maps every clipped vertex to exactly -1 or 1, and those two spikes
     * say nothing about the shape of the distribution.
     */
    std::vector<double>
    interior_peak(Histogram h)
    {
      h.count.front() = h.count.back() = 0;
      return h.peaks(1, 5);
    }

    int
    stats_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(args,
                           surface_flags,
                           with(surface_options,
                                {"--lgi-radius", "--depth-band", "--out"}));
      cl.expect_positional(1,
                           "sulcus-morph stats IN [--saddle-band B] "
                           "[--lgi-radius R] [--depth-band B] [--out OUT] "
                           "[--json]");
      AnalysedSurface s     = analyse(cl, cl.positional()[0]);
      auto            start = Clock::now();
      const double    band  = cl.number("--saddle-band", 0.125, 0, 0.5);
      const auto      classes
        = shape_class_fractions(s.shape_index, s.weights, band);
      const Histogram si = make_histogram(s.shape_index, s.weights, -1, 1, 200);
      const Histogram hr = make_histogram(s.rescaled, s.weights, -1, 1, 200);
      const Histogram hu
        = make_histogram(s.rescaled_unclipped, s.weights, -1, 1, 200);
      s.seconds["histograms"] = seconds_since(start);
      const GlobalMeasures g  = global_measures(*s.mesh);
      s.seconds["hull"]       = g.hull_seconds;
      s.seconds["depth"]      = g.depth_seconds;

      JsonObject fractions;
      fractions.add("sulcal_pit", classes.sulcal_pit)
        .add("sulcal_saddle", classes.sulcal_saddle)
        .add("saddle", classes.saddle)
        .add("gyral_saddle", classes.gyral_saddle)
        .add("gyral_node", classes.gyral_node)
        .add("saddle_band", band);
      double depth_mean = 0;
      for (const double d : g.sulcal_depth)
        depth_mean += d;
      depth_mean /= g.sulcal_depth.size();

      const CurvatureIndices indices
        = curvature_indices(s.curvature.k1,
                            s.curvature.k2,
                            s.mesh->vertex_areas());
      // Schaer's 25 mm on an adult hemisphere about 170 mm long.
      const auto              box  = s.mesh->bounding_box();
      const double            size = std::max({box.second[0] - box.first[0],
                                               box.second[1] - box.first[1],
                                               box.second[2] - box.first[2]});
      const LocalGyrification lgi  = local_gyrification(
        *s.mesh, g.hull, cl.number("--lgi-radius", 0.15 * size, 1e-300, 1e300));
      s.seconds["lgi"] = lgi.seconds;
      start            = Clock::now();
      const std::vector<double> geodesic
        = geodesic_depth(*s.mesh,
                         g.sulcal_depth,
                         cl.number("--depth-band", 0.01 * size, 0, 1e300));
      s.seconds["geodesic_depth"] = seconds_since(start);
      if (cl.has("--out"))
      {
        VertexFields f;
        f.scalars = {{"SI", &s.shape_index},
                     {"H", &s.curvature.mean},
                     {"H_rescaled", &s.rescaled},
                     {"sulcal_depth", &g.sulcal_depth},
                     {"geodesic_depth", &geodesic},
                     {"LGI", &lgi.vertex}};
        write_vertex_fields(*s.mesh, f, cl.value("--out", ""));
      }
      JsonObject lgi_summary;
      lgi_summary.add("radius", lgi.radius)
        .add("mean",
             std::accumulate(lgi.vertex.begin(), lgi.vertex.end(), 0.)
               / lgi.vertex.size())
        .add("min", *std::min_element(lgi.vertex.begin(), lgi.vertex.end()))
        .add("max", *std::max_element(lgi.vertex.begin(), lgi.vertex.end()));

      JsonObject j = mesh_summary(*s.mesh);
      j.add("area", g.area)
        .add("volume", g.volume)
        .add("hull_area", g.hull_area)
        .add("gyrification_index", g.gyrification_index)
        .add("folding_index", indices.folding_index)
        .add("intrinsic_curvature_index", indices.intrinsic_curvature_index)
        .add("local_gyrification_index", lgi_summary)
        .add("sulcal_depth_mean", depth_mean)
        .add("sulcal_depth_max",
             *std::max_element(g.sulcal_depth.begin(), g.sulcal_depth.end()))
        .add("geodesic_depth_mean",
             std::accumulate(geodesic.begin(), geodesic.end(), 0.)
               / geodesic.size())
        .add("geodesic_depth_max",
             *std::max_element(geodesic.begin(), geodesic.end()))
        .add("si_fractions", fractions)
        .add("si_peaks", si.peaks(2, 5))
        .add("h_rescaled_peak", interior_peak(hr))
        .add("h_rescaled_peak_unclipped", hu.peaks(1, 5))
        .add("curvature", curvature_summary(s));
      add_timings(cl, s.seconds, j);
      report(cl, j);
      return 0;
    }

    int
    hemisphere_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(
        args,
        {"--json", "--repair", "--no-normalise"},
        {"--side", "--axis", "--plane", "--out", "--min-component"});
      cl.expect_positional(1,
                           "sulcus-morph hemisphere IN --side left|right "
                           "[--axis x|y|z] [--plane auto|X] --out OUT");
      const std::string side = cl.value("--side", "");
      if (side != "left" && side != "right")
        throw InputError("<command line>",
                         0,
                         "hemisphere needs --side left or --side right");
      if (!cl.has("--out"))
        throw InputError("<command line>", 0, "hemisphere needs --out FILE");
      const std::string axis_name = cl.value("--axis", "x");
      if (axis_name != "x" && axis_name != "y" && axis_name != "z")
        throw InputError("<command line>",
                         0,
                         "--axis must be x, y or z, not '" + axis_name + "'");
      const unsigned int            axis = axis_name[0] - 'x';
      std::map<std::string, double> seconds;
      const auto   whole = load_mesh(cl, cl.positional()[0], seconds);
      const auto   box   = whole->bounding_box();
      const double plane = (cl.value("--plane", "auto") == "auto")
                             ? fit_mid_plane(*whole, axis)
                             : cl.number("--plane", 0, -1e300, 1e300);

      // Left is the side of smaller coordinates (RAS convention along x).
      const SurfaceMesh half = cut_by_plane(
        {whole->vertices(), whole->triangles()}, axis, plane, side == "left");
      if (half.triangles.empty())
        throw InputError("<command line>",
                         0,
                         "the plane " + axis_name + " = "
                           + std::to_string(plane) + " leaves nothing on the "
                           + side + " side");
      TriangleMesh::Options largest;
      largest.keep_largest_only   = true;
      largest.repair_non_manifold = true;
      const TriangleMesh cut(half, cl.positional()[0], largest);
      DiskRepairReport   repair;
      SurfaceMesh        disk = make_disk(cut, repair);

      // Normalise by L = Lx / 2, the half-width of the whole brain, about
      // the centre of its bounding box.
      const double L = 0.5 * (box.second[axis] - box.first[axis]);
      if (!(L > 0) && !cl.has("--no-normalise"))
        throw InputError(cl.positional()[0],
                         0,
                         "the surface has no extent along " + axis_name
                           + ", so L = Lx/2 is 0; use --no-normalise or "
                             "another --axis");
      const dealii::Point<3> centre = 0.5 * (box.first + box.second);
      if (!cl.has("--no-normalise"))
        for (auto &p : disk.vertices)
          p = dealii::Point<3>((p - centre) / L);
      const TriangleMesh result(disk, cl.value("--out", ""));
      write_vertex_fields(result, VertexFields(), cl.value("--out", ""));

      JsonObject j = mesh_summary(result);
      j.add("side", side)
        .add("axis", axis_name)
        .add("plane", plane)
        .add("L", L)
        .add("euler_characteristic", result.euler_characteristic())
        .add("area", result.area())
        .add("repairs", repair.notes());
      report(cl, j);
      return 0;
    }

    std::vector<unsigned int>
    parse_levels(const std::string &text)
    {
      std::vector<unsigned int> levels;
      std::stringstream         in(text);
      std::string               item;
      while (std::getline(in, item, ','))
      {
        char      *end = nullptr;
        const long l   = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || l < 0 || l > 9)
          throw InputError("<command line>",
                           0,
                           "--levels needs a comma-separated list of "
                           "levels 0..9, not '"
                             + text + "'");
        levels.push_back(l);
      }
      return levels;
    }

    int
    accuracy_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(args,
                           {"--json"},
                           {"--method",
                            "--rings",
                            "--radius",
                            "--mesh",
                            "--levels",
                            "--jitter",
                            "--seed"});
      cl.expect_positional(1,
                           "sulcus-morph accuracy sphere|ellipsoid|torus|"
                           "cylinder [--mesh regular|jittered|marching] "
                           "[--levels 0,1,2,3] [--method M]");
      const AnalyticSurface surface(cl.positional()[0]);
      const TestMeshKind    kind
        = parse_test_mesh_kind(cl.value("--mesh", "regular"));
      CurvatureOptions options;
      options.method = parse_curvature_method(cl.value("--method", "jet3"));
      options.rings  = cl.integer("--rings", 3, 1, 10);
      options.radius = cl.number("--radius", 0, 0, 10);
      const double       jitter = cl.number("--jitter", 0.3, 0, 0.45);
      const unsigned int seed   = cl.integer("--seed", 1, 0, 1u << 30);

      std::vector<CurvatureErrors> rows;
      for (const unsigned int level :
           parse_levels(cl.value("--levels", "0,1,2,3")))
      {
        const TriangleMesh mesh(surface.mesh(kind, level, jitter, seed),
                                surface.name());
        rows.push_back(curvature_errors(surface, mesh, options));
        rows.back().level = level;
      }

      const auto order = [&](std::size_t i, double CurvatureErrors::*e)
      {
        if (i == 0 || rows[i].*e == 0 || rows[i - 1].*e == 0)
          return std::nan("");
        return std::log(rows[i - 1].*e / rows[i].*e)
               / std::log(rows[i - 1].h / rows[i].h);
      };
      if (cl.has("--json"))
      {
        JsonObject                                 j;
        std::map<std::string, std::vector<double>> columns;
        const std::vector<std::pair<const char *, double CurvatureErrors::*>>
                            measured = {{"H_rms", &CurvatureErrors::mean_rms},
                                        {"H_max", &CurvatureErrors::mean_max},
                                        {"K_rms", &CurvatureErrors::gauss_rms},
                                        {"K_max", &CurvatureErrors::gauss_max},
                                        {"SI_rms", &CurvatureErrors::si_rms},
                                        {"SI_max", &CurvatureErrors::si_max}};
        std::vector<double> h, n;
        for (const auto &r : rows)
        {
          h.push_back(r.h);
          n.push_back(r.n_vertices);
        }
        j.add("surface", surface.name())
          .add("mesh", cl.value("--mesh", "regular"))
          .add("method", curvature_method_name(options.method))
          .add("n_vertices", n)
          .add("h", h);
        for (const auto &[name, member] : measured)
        {
          std::vector<double> e, o;
          for (std::size_t i = 0; i < rows.size(); ++i)
          {
            e.push_back(rows[i].*member);
            o.push_back(order(i, member));
          }
          j.add(name, e).add(std::string(name) + "_order", o);
        }
        std::cout << j << std::endl;
        return 0;
      }
      std::printf("# %s, %s mesh, %s\n# level n_vertices h H_rms order H_max "
                  "K_rms order K_max SI_rms SI_max\n",
                  surface.name().c_str(),
                  cl.value("--mesh", "regular").c_str(),
                  curvature_method_name(options.method).c_str());
      for (std::size_t i = 0; i < rows.size(); ++i)
      {
        const auto &r = rows[i];
        std::printf("%u %u %.4g %.3e %.2f %.3e %.3e %.2f %.3e %.3e %.3e\n",
                    r.level,
                    r.n_vertices,
                    r.h,
                    r.mean_rms,
                    order(i, &CurvatureErrors::mean_rms),
                    r.mean_max,
                    r.gauss_rms,
                    order(i, &CurvatureErrors::gauss_rms),
                    r.gauss_max,
                    r.si_rms,
                    r.si_max);
      }
      return 0;
    }

    int
    sample_command(const std::vector<std::string> &args)
    {
      const CommandLine cl(
        args,
        {"--json", "--inward"},
        {"--out", "--mesh", "--level", "--jitter", "--seed", "--noise"});
      cl.expect_positional(1,
                           "sulcus-morph sample sphere|ellipsoid|torus|"
                           "cylinder --out OUT.(ply|vtu|csv|off) [--mesh KIND] "
                           "[--level L] [--noise A] [--inward]");
      if (!cl.has("--out"))
        throw InputError("<command line>", 0, "sample needs --out FILE");
      const AnalyticSurface surface(cl.positional()[0]);
      SurfaceMesh           sampled
        = surface.mesh(parse_test_mesh_kind(cl.value("--mesh", "regular")),
                       cl.integer("--level", 2, 0, 9),
                       cl.number("--jitter", 0.3, 0, 0.45),
                       cl.integer("--seed", 1, 0, 1u << 30));
      // Optional noise along the normal, a fraction of the mean edge length,
      // for benchmark surfaces that are rough like reconstructions.
      const double noise = cl.number("--noise", 0, 0, 1);
      if (noise > 0)
      {
        std::vector<dealii::Tensor<1, 3>> normals;
        for (const auto &p : sampled.vertices)
          normals.push_back(surface.gradient(p) / surface.gradient(p).norm());
        add_normal_noise(sampled.vertices,
                         normals,
                         noise
                           * mean_edge_length(sampled.vertices,
                                              sampled.triangles),
                         7);
      }
      // Outwards, or inwards on request (to test orientation handling).
      const TriangleMesh outwards(sampled, surface.name());
      SurfaceMesh        oriented{outwards.vertices(), outwards.triangles()};
      if (cl.has("--inward"))
        for (auto &t : oriented.triangles)
          std::swap(t[1], t[2]);
      TriangleMesh::Options keep;
      keep.orient_outwards = false;
      const TriangleMesh mesh(oriented, surface.name(), keep);
      write_vertex_fields(mesh, VertexFields(), cl.value("--out", ""));
      JsonObject j = mesh_summary(mesh);
      report(cl, j);
      return 0;
    }
  } // namespace



  std::string
  morph_usage()
  {
    return "usage: sulcus-morph SUBCOMMAND ...\n"
           "  curvature IN [--out OUT.(vtu|ply|csv)] [--png PIC.png] "
           "[--view -x|x|-y|y|-z|z]\n"
           "  histogram IN --field SI|H|Hrescaled|K|curvedness [--bins N] "
           "[--out hist.csv] [--png hist.png]\n"
           "  stats IN [--saddle-band B] [--lgi-radius R] [--out OUT]\n"
           "  hemisphere IN --side left|right [--axis x|y|z] [--plane "
           "auto|X] --out OUT [--no-normalise]\n"
           "  diskmap IN [--out OUT.vtu] [--png PIC.png] [--histograms "
           "PREFIX] [--map fast|harmonic|tutte]\n"
           "    [--no-area-correction] [--cut auto|none|AXIS:min|max:F]\n"
           "  similarity A B [--landmarks-a FA --landmarks-b FB] [--field "
           "SI|Hrescaled] [--mirror-b x|y|z]\n"
           "    [--interpolation barycentric|nearest] [--null-samples N] "
           "[--out OUT.vtu] [--png PIC.png]\n"
           "  perturb IN --out OUT [--smooth N] [--noise A] [--seed S]\n"
           "  convert IN --out OUT [--data FILE[,FILE...]]   (per-vertex "
           "data: FreeSurfer curv, GIfTI)\n"
           "  accuracy sphere|ellipsoid|torus|cylinder [--mesh "
           "regular|jittered|marching] [--levels 0,1,2]\n"
           "  sample sphere|ellipsoid|torus|cylinder --out OUT [--mesh KIND] "
           "[--level L]\n"
           "surface options: --method jet2|jet3|cotangent (jet3), --rings K "
           "(3), --radius R,\n"
           "  --clip none|sigma:K|percentile:P (sigma:1), --weight "
           "vertex|area, --repair,\n"
           "  --min-component F (0.05), --keep-orientation, --json, --timings\n"
           "IN: .off .ply .stl .obj .vtk .vtu .gii, FreeSurfer surfaces "
           "(lh.pial, ...); OUT also .curv\n"
           "  and .pial|.white|.inflated|.sphere|.orig|.smoothwm; see "
           "doc/morphometry.md\n";
  }



  int
  run_morph_command(const std::vector<std::string> &args)
  {
    const std::map<std::string,
                   std::function<int(const std::vector<std::string> &)>>
               commands = {{"curvature", curvature_command},
                           {"histogram", histogram_command},
                           {"stats", stats_command},
                           {"accuracy", accuracy_command},
                           {"sample", sample_command},
                           {"hemisphere", hemisphere_command},
                           {"diskmap", diskmap_command},
                           {"similarity", similarity_command},
                           {"perturb", perturb_command},
                           {"convert", convert_command}};
    const auto it       = commands.find(args.at(0));
    if (it == commands.end())
      throw InputError("<command line>",
                       0,
                       "unknown subcommand '" + args[0]
                         + "' (known: curvature, histogram, stats, "
                           "hemisphere, diskmap, similarity, accuracy, "
                           "sample, perturb, convert)");
    return it->second(std::vector<std::string>(args.begin() + 1, args.end()));
  }
} // namespace sulcus
