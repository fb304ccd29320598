// sulcus-morph perturb: subdivided, smoothed or noisy copies of a surface
// for robustness tests.

#include <sulcus/base/input_error.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/vertex_field_output.h>
#include <sulcus/surface/surface_smoothing.h>

#include <algorithm>
#include <map>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;
  } // namespace



  int
  perturb_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         {"--json", "--repair", "--keep-orientation"},
                         {"--out",
                          "--smooth",
                          "--noise",
                          "--seed",
                          "--subdivide",
                          "--min-component"});
    cl.expect_positional(1,
                         "sulcus-morph perturb IN --out OUT [--subdivide N] "
                         "[--smooth N] [--noise A]");
    if (!cl.has("--out"))
      throw InputError("<command line>", 0, "perturb needs --out FILE");
    std::map<std::string, double> seconds;
    auto mesh = load_mesh(cl, cl.positional()[0], seconds);
    // 1-to-4 midpoint subdivision first (large test surfaces of a real
    // shape), the new vertices on the straight edges.
    for (unsigned int level = 0, n = cl.integer("--subdivide", 0, 0, 6);
         level < n;
         ++level)
    {
      SurfaceMesh finer{mesh->vertices(), {}};
      std::map<std::pair<unsigned int, unsigned int>, unsigned int> midpoint;
      const auto middle = [&](unsigned int a, unsigned int b)
      {
        const auto key = std::minmax(a, b);
        const auto it  = midpoint.find(key);
        if (it != midpoint.end())
          return it->second;
        finer.vertices.push_back(0.5 * (mesh->vertex(a) + mesh->vertex(b)));
        return midpoint[key] = finer.vertices.size() - 1;
      };
      for (const auto &t : mesh->triangles())
      {
        const unsigned int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]),
                           ca = middle(t[2], t[0]);
        finer.triangles.push_back({{t[0], ab, ca}});
        finer.triangles.push_back({{ab, t[1], bc}});
        finer.triangles.push_back({{ca, bc, t[2]}});
        finer.triangles.push_back({{ab, bc, ca}});
      }
      TriangleMesh::Options keep;
      keep.orient_outwards = false;
      mesh = std::make_unique<TriangleMesh>(finer, mesh->source(), keep);
    }
    // Laplacian smoothing with half steps (the umbrella operator), then
    // noise along the vertex normal, a fraction of the mean edge length.
    std::vector<dealii::Point<3>> x = mesh->vertices();
    smooth_vertices(x,
                    mesh->triangles(),
                    cl.integer("--smooth", 0, 0, 1000),
                    Smoothing::laplacian);
    const double noise = cl.number("--noise", 0, 0, 1);
    if (noise > 0)
    {
      std::vector<dealii::Tensor<1, 3>> normals;
      for (unsigned int v = 0; v < mesh->n_vertices(); ++v)
        normals.push_back(mesh->vertex_normal(v));
      add_normal_noise(x,
                       normals,
                       noise * mean_edge_length(x, mesh->triangles()),
                       cl.integer("--seed", 1, 0, 1u << 30));
    }
    TriangleMesh::Options keep;
    keep.orient_outwards = false;
    const TriangleMesh result({x, mesh->triangles()},
                              cl.value("--out", ""),
                              keep);
    write_vertex_fields(result, VertexFields(), cl.value("--out", ""));
    JsonObject j = mesh_summary(result);
    j.add("area", result.area()).add("area_before", mesh->area());
    report(cl, j);
    return 0;
  }
} // namespace sulcus
