#include <sulcus/geometry/scene.h>

namespace sulcus
{
  template <int dim>
  void
  Scene<dim>::declare_parameters(ParameterHandler &prm)
  {
    PluginList<Scene<2>>::declare_selection(
      prm,
      "Scene",
      "Type",
      "ellipsoid",
      "The geometry and its supports; each has a subsection of its own "
      "below.");
  }



  template <int dim>
  std::unique_ptr<Scene<dim>>
  Scene<dim>::create(ParameterHandler &prm)
  {
    return PluginList<Scene<dim>>::create_selected(prm, "Scene", "Type");
  }



  template <int dim>
  void
  Scene<dim>::fit_to_surface(parallel::distributed::Triangulation<dim> &)
  {
  }



  template <int dim>
  void
  Scene<dim>::place(parallel::distributed::Triangulation<dim> &,
                    const Placement<dim> &)
  {
    AssertThrow(false,
                ExcMessage("this scene cannot be moved onto a previous "
                           "stage (StageDescription refuses it)"));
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
  std::function<Point<dim>(const Point<dim> &)>
  Scene<dim>::from_input_file() const
  {
    return {};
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
