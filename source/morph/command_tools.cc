#include <sulcus/base/input_error.h>
#include <sulcus/morph/command_tools.h>

#include <sys/resource.h>

#include <iostream>
#include <random>

namespace sulcus
{
  namespace command_tools
  {
    const std::set<std::string> surface_flags
      = {"--json", "--repair", "--keep-orientation", "--timings"};
    const std::set<std::string> surface_options = {"--method",
                                                   "--rings",
                                                   "--radius",
                                                   "--clip",
                                                   "--min-component",
                                                   "--weight",
                                                   "--saddle-band"};

    std::set<std::string>
    with(std::set<std::string> base, const std::set<std::string> &more)
    {
      base.insert(more.begin(), more.end());
      return base;
    }

    TriangleMesh::Options
    mesh_options(const CommandLine &cl)
    {
      TriangleMesh::Options options;
      options.orient_outwards     = !cl.has("--keep-orientation");
      options.repair_non_manifold = cl.has("--repair");
      options.min_component_fraction
        = cl.number("--min-component", options.min_component_fraction, 0, 1);
      return options;
    }

    std::unique_ptr<TriangleMesh>
    checked_mesh(const SurfaceMesh           &surface,
                 const std::string           &file,
                 const TriangleMesh::Options &options)
    {
      auto mesh = std::make_unique<TriangleMesh>(surface, file, options);
      for (const auto &w : mesh->repair_report().warnings())
        std::cerr << "sulcus-morph: warning: " << file << ": " << w
                  << std::endl;
      return mesh;
    }

    std::unique_ptr<TriangleMesh>
    load_mesh(const CommandLine             &cl,
              const std::string             &file,
              std::map<std::string, double> &seconds)
    {
      auto       start    = Clock::now();
      const auto surface  = read_surface(file);
      seconds["read"]     = seconds_since(start);
      start               = Clock::now();
      auto mesh           = checked_mesh(surface, file, mesh_options(cl));
      seconds["topology"] = seconds_since(start);
      return mesh;
    }

    AnalysedSurface
    analyse(const CommandLine &cl, const std::string &file)
    {
      std::map<std::string, double> seconds;
      auto                          mesh = load_mesh(cl, file, seconds);
      AnalysedSurface               s    = analyse(cl, std::move(mesh));
      s.seconds.insert(seconds.begin(), seconds.end());
      return s;
    }

    AnalysedSurface
    analyse(const CommandLine &cl, std::unique_ptr<TriangleMesh> mesh)
    {
      AnalysedSurface s;
      s.mesh           = std::move(mesh);
      s.options.method = parse_curvature_method(cl.value("--method", "jet3"));
      s.options.rings  = cl.integer("--rings", 3, 1, 10);
      s.options.radius = cl.number("--radius", 0, 0, 1e300);
      s.clip           = RescaleClip::parse(cl.value("--clip", "sigma:1"));
      const std::string weight = cl.value("--weight", "vertex");
      if (weight != "vertex" && weight != "area")
        throw InputError("<command line>",
                         0,
                         "--weight must be vertex or area, not '" + weight
                           + "'");

      const auto start       = Clock::now();
      s.curvature            = estimate_curvature(*s.mesh, s.options);
      s.seconds["curvature"] = seconds_since(start);
      const unsigned int nv  = s.mesh->n_vertices();
      s.shape_index.resize(nv);
      s.curvedness.resize(nv);
      for (unsigned int v = 0; v < nv; ++v)
      {
        s.shape_index[v] = s.curvature.shape_index(v);
        s.curvedness[v]  = s.curvature.curvedness(v);
      }
      s.rescaled = rescaled_mean_curvature(s.curvature.mean, s.clip);
      s.rescaled_unclipped
        = rescaled_mean_curvature(s.curvature.mean, RescaleClip::parse("none"));
      if (weight == "area")
        s.weights = s.mesh->vertex_areas();
      return s;
    }

    const std::vector<double> &
    field_values(const AnalysedSurface &s, const std::string &field)
    {
      if (field == "SI")
        return s.shape_index;
      if (field == "Hrescaled")
        return s.rescaled;
      if (field == "H")
        return s.curvature.mean;
      if (field == "K")
        return s.curvature.gauss;
      if (field == "curvedness")
        return s.curvedness;
      throw InputError("<command line>",
                       0,
                       "unknown field '" + field
                         + "' (known: SI, Hrescaled, H, K, curvedness)");
    }

    JsonObject
    mesh_summary(const TriangleMesh &mesh)
    {
      JsonObject j;
      j.add("n_vertices", mesh.n_vertices())
        .add("n_faces", mesh.n_faces())
        .add("n_input_vertices", mesh.n_input_vertices())
        .add("components", mesh.n_components())
        .add("boundary_loops", mesh.n_boundary_loops())
        .add("genus", mesh.genus())
        .add("closed", mesh.closed())
        .add("warnings", mesh.repair_report().warnings());
      return j;
    }

    JsonObject
    curvature_summary(const AnalysedSurface &s)
    {
      const auto &H = s.curvature.mean;
      JsonObject  j;
      j.add("method", curvature_method_name(s.options.method))
        .add("rings", s.options.rings)
        .add("radius", s.options.radius)
        .add("clip", s.clip.to_string())
        .add("reduced_fits", s.curvature.reduced_fits)
        .add("H_percentiles_1_50_99",
             std::vector<double>{quantile(H, 0.01),
                                 quantile(H, 0.5),
                                 quantile(H, 0.99)});
      return j;
    }

    void
    add_timings(const CommandLine                   &cl,
                const std::map<std::string, double> &seconds,
                JsonObject                          &j)
    {
      if (!cl.has("--timings"))
        return;
      JsonObject t;
      for (const auto &[name, s] : seconds)
        t.add(name, s);
      rusage usage;
      getrusage(RUSAGE_SELF, &usage);
      j.add("seconds", t).add("max_rss_mb", usage.ru_maxrss / 1024.);
    }

    double
    mean_edge_length(const std::vector<dealii::Point<3>>            &points,
                     const std::vector<std::array<unsigned int, 3>> &triangles)
    {
      double sum = 0;
      for (const auto &t : triangles)
        sum += points[t[0]].distance(points[t[1]]);
      return triangles.empty() ? 0. : sum / triangles.size();
    }

    void
    add_normal_noise(std::vector<dealii::Point<3>>           &points,
                     const std::vector<dealii::Tensor<1, 3>> &unit_normals,
                     const double                             amplitude,
                     const unsigned int                       seed)
    {
      std::mt19937                           random(seed);
      std::uniform_real_distribution<double> uniform(-1, 1);
      for (std::size_t v = 0; v < points.size(); ++v)
        points[v] += amplitude * uniform(random) * unit_normals[v];
    }

    void
    report(const CommandLine &cl, const JsonObject &j)
    {
      if (cl.has("--json"))
      {
        std::cout << j << std::endl;
        return;
      }
      // The human form: the same content, one member a line.
      std::string text   = j.str();
      int         depth  = 0;
      bool        quoted = false;
      std::string line;
      for (std::size_t i = 1; i + 1 < text.size(); ++i)
      {
        const char c = text[i];
        if (c == '"' && text[i - 1] != '\\')
          quoted = !quoted;
        if (!quoted && (c == '{' || c == '['))
          ++depth;
        if (!quoted && (c == '}' || c == ']'))
          --depth;
        if (!quoted && c == ',' && depth == 0)
        {
          std::cout << line << '\n';
          line.clear();
          continue;
        }
        if (!(c == '"' && depth == 0))
          line += (!quoted && c == ':' && depth == 0) ? std::string(": ")
                                                      : std::string(1, c);
      }
      std::cout << line << std::endl;
    }
  } // namespace command_tools
} // namespace sulcus
