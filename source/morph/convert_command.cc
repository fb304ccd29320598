// sulcus-morph convert: a surface and its per-vertex data from one format
// into another (FreeSurfer, GIfTI, VTU, PLY, CSV, OFF), e.g. lh.pial with
// lh.sulc and lh.thickness into one .vtu for ParaView, or a result of
// sulcus-morph into curv files for freeview.

#include <sulcus/base/input_error.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_commands.h>
#include <sulcus/morph/vertex_field_output.h>
#include <sulcus/surface/surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    using namespace command_tools;

    /** The comma-separated parts of @p list, empty parts left out. */
    std::vector<std::string>
    split(const std::string &list)
    {
      std::vector<std::string> parts;
      std::stringstream        in(list);
      for (std::string part; std::getline(in, part, ',');)
        if (!part.empty())
          parts.push_back(part);
      return parts;
    }
  } // namespace



  int
  convert_command(const std::vector<std::string> &args)
  {
    const CommandLine cl(args,
                         {"--json", "--repair", "--keep-orientation"},
                         {"--out", "--data", "--min-component"});
    cl.expect_positional(1,
                         "sulcus-morph convert IN --out OUT [--data "
                         "FILE[,FILE...]]");
    if (!cl.has("--out"))
      throw InputError("<command line>", 0, "convert needs --out FILE");
    std::map<std::string, double> seconds;
    const std::string             in   = cl.positional()[0];
    const auto                    mesh = load_mesh(cl, in, seconds);

    // The data are in the file's vertex order; the mesh may have dropped
    // or split vertices, which input_index() maps back.
    std::vector<std::pair<std::string, std::vector<double>>> fields;
    for (const std::string &file : split(cl.value("--data", "")))
      for (auto &[name, values] : read_vertex_data(file))
      {
        if (values.size() != mesh->n_input_vertices())
          throw InputError(file,
                           0,
                           "has " + std::to_string(values.size())
                             + " values, but " + in + " has "
                             + std::to_string(mesh->n_input_vertices())
                             + " vertices");
        for (const auto &f : fields)
          if (f.first == name)
            throw InputError(file,
                             0,
                             "a second field named '" + name
                               + "' (the fields written must have distinct "
                                 "names)");
        std::vector<double> on_mesh(mesh->n_vertices());
        for (unsigned int v = 0; v < mesh->n_vertices(); ++v)
          on_mesh[v] = values[mesh->input_index(v)];
        fields.emplace_back(name, std::move(on_mesh));
      }

    VertexFields out;
    for (const auto &[name, values] : fields)
      out.scalars.emplace_back(name, &values);
    write_vertex_fields(*mesh, out, cl.value("--out", ""));

    JsonObject               j = mesh_summary(*mesh);
    std::vector<std::string> names;
    JsonObject               ranges;
    for (const auto &[name, values] : fields)
    {
      names.push_back(name);
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      double mean         = 0.;
      for (const double x : values)
        mean += x / values.size();
      JsonObject r;
      r.add("min", values.empty() ? 0. : *lo)
        .add("max", values.empty() ? 0. : *hi)
        .add("mean", mean);
      ranges.add(name, r);
    }
    j.add("area", mesh->area())
      .add("fields", names)
      .add("field_ranges", ranges);
    report(cl, j);
    return 0;
  }
} // namespace sulcus
