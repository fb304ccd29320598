#include <sulcus/base/input_error.h>
#include <sulcus/geometry/scene.h>
#include <sulcus/model/vertex_mask.h>
#include <sulcus/physics/growth_law.h>
#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/volume_mesh.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace sulcus
{
  template <int dim>
  void
  VertexMask<dim>::read(const GrowthLaw<dim> &growth, const Scene<dim> &scene)
  {
    file_vertices.clear();
    values.clear();
    tree.clear();
    const std::string &file = growth.mask_data_file();
    if (file.empty())
      return;
    const std::string entry = "Growth/Growth mask data";
    if (dim != 3 || !scene.from_input_file())
      throw InputError(entry,
                       "mask data belongs to the vertices of an imported "
                       "brain's surface file (Scene/Type = mesh); this scene "
                       "has none (an expression mask is Growth/Growth mask)");
    const std::string surface_file = scene.mesh_source();
    if (is_tet_mesh_file(surface_file))
      throw InputError(entry,
                       "mask data needs a surface file in Scene/Mesh/File, "
                       "and '"
                         + surface_file + "' is a volume mesh");
    const SurfaceMesh   surface = read_surface(surface_file);
    const VertexScalars fields  = read_vertex_data(file);
    std::string         names;
    for (const auto &field : fields)
      names += (names.empty() ? "" : ", ") + field.first;
    const std::string         &name   = growth.mask_data_field();
    const std::vector<double> *chosen = nullptr;
    for (const auto &field : fields)
      if (field.first == name || (name.empty() && fields.size() == 1))
        chosen = &field.second;
    if (chosen == nullptr)
      throw InputError(file,
                       0,
                       name.empty()
                         ? "has " + std::to_string(fields.size()) + " fields ("
                             + names + "): name one in Growth/Growth mask field"
                         : "has no field '" + name + "' (it has " + names
                             + ")");
    if (chosen->size() != surface.vertices.size())
      throw InputError(file,
                       0,
                       "has " + std::to_string(chosen->size())
                         + " values, but the surface file " + surface_file
                         + " has " + std::to_string(surface.vertices.size())
                         + " vertices");
    for (unsigned int v = 0; v < chosen->size(); ++v)
      if (!std::isfinite((*chosen)[v]))
        throw InputError(file,
                         0,
                         "the value at vertex " + std::to_string(v)
                           + " is not a finite number");
    values = *chosen;
    for (const auto &p : surface.vertices)
    {
      Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = p[d];
      file_vertices.push_back(x);
    }
  }



  template <int dim>
  void
  VertexMask<dim>::place(const Scene<dim> &scene)
  {
    if (values.empty())
      return;
    const auto        to_mesh = scene.from_input_file();
    std::vector<Leaf> leaves;
    leaves.reserve(file_vertices.size());
    for (unsigned int v = 0; v < file_vertices.size(); ++v)
      leaves.emplace_back(to_mesh(file_vertices[v]), v);
    tree = pack_rtree(leaves);
  }



  template <int dim>
  bool
  VertexMask<dim>::active() const
  {
    return !values.empty();
  }



  template <int dim>
  double
  VertexMask<dim>::value(const Point<dim> &x) const
  {
    std::vector<Leaf> nearest;
    tree.query(boost::geometry::index::nearest(x, 1),
               std::back_inserter(nearest));
    return std::clamp(values[nearest.front().second], 0., 1.);
  }



  template class VertexMask<2>;
  template class VertexMask<3>;
} // namespace sulcus
