#include <sulcus/geometry/scene.h>

namespace sulcus
{
  template <int dim>
  void
  Scene<dim>::declare_parameters(ParameterHandler &prm)
  {
    using List = PluginList<Scene<2>>;
    prm.enter_subsection("Scene");
    prm.declare_entry("Type",
                      "ellipsoid",
                      Patterns::Selection(List::pattern()),
                      "The geometry and its supports; each has a subsection "
                      "of its own below. "
                        + List::documentation());
    prm.leave_subsection();
    List::declare_parameters(prm);
  }



  template <int dim>
  std::unique_ptr<Scene<dim>>
  Scene<dim>::create(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    const std::string name = prm.get("Type");
    prm.leave_subsection();
    auto scene = PluginList<Scene<dim>>::create(name, "Scene/Type");
    scene->parse_parameters(prm);
    return scene;
  }



  template <int dim>
  void
  Scene<dim>::fit_to_surface(parallel::distributed::Triangulation<dim> &)
  {
  }



  template <int dim>
  std::vector<std::string>
  Scene<dim>::mesh_report(const Triangulation<dim> &,
                          const SurfaceDistance<dim> &) const
  {
    return {};
  }



  template <int dim>
  std::vector<std::string>
  Scene<dim>::validate_files(MPI_Comm) const
  {
    return {};
  }



  template <int dim>
  std::string
  Scene<dim>::mesh_source() const
  {
    return "Scene";
  }



  template <int dim>
  bool
  Scene<dim>::has_closed_surface() const
  {
    return true;
  }



  template <int dim>
  bool
  Scene<dim>::constrains_whole_boundary() const
  {
    return false;
  }



  template <int dim>
  std::optional<SymmetryPlane>
  Scene<dim>::symmetry_plane() const
  {
    return std::nullopt;
  }



  template <int dim>
  std::set<types::boundary_id>
  Scene<dim>::outer_surface_ids() const
  {
    return {BoundaryId::outer};
  }



  template class Scene<2>;
  template class Scene<3>;
} // namespace sulcus
