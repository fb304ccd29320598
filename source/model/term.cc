#include <sulcus/model/term.h>

namespace sulcus
{
  template <int dim>
  void
  Term<dim>::parse_parameters(ParameterHandler &)
  {
  }



  template <int dim>
  void
  Term<dim>::initialize(const ModelAccess<dim> &)
  {
  }



  template <int dim>
  bool
  Term<dim>::enabled() const
  {
    return true;
  }



  template <int dim>
  bool
  Term<dim>::is_elastic_energy() const
  {
    return false;
  }



  template <int dim>
  TermNeeds
  Term<dim>::needs() const
  {
    return TermNeeds();
  }



  template <int dim>
  void
  Term<dim>::set_time(double, double)
  {
  }



  template <int dim>
  void
  Term<dim>::reinit()
  {
  }



  template <int dim>
  typename Term<dim>::CellPart
  Term<dim>::cell_part() const
  {
    return CellPart::cells;
  }



  template <int dim>
  bool
  Term<dim>::point_stress(unsigned int,
                          unsigned int,
                          const Tensor<2, dim> *,
                          const double *,
                          Tensor<2, dim> *,
                          double &)
  {
    return true;
  }



  template <int dim>
  bool
  Term<dim>::assemble_cell(const CellState<dim> &, LocalSystem &, double &)
  {
    return true;
  }



  template <int dim>
  Point<dim>
  Term<dim>::refused_at() const
  {
    return Point<dim>();
  }



  template <int dim>
  bool
  Term<dim>::assemble_global(const TrilinosWrappers::MPI::Vector &,
                             bool,
                             const AddLocal &,
                             double &)
  {
    return true;
  }



  template <int dim>
  std::vector<std::vector<types::global_dof_index>>
  Term<dim>::coupled_dofs() const
  {
    return {};
  }



  template <int dim>
  bool
  Term<dim>::couplings_changed() const
  {
    return false;
  }



  template <int dim>
  void
  Term<dim>::prepare_step(const TrilinosWrappers::MPI::Vector &,
                          const TrilinosWrappers::MPI::Vector *)
  {
  }



  template <int dim>
  bool
  Term<dim>::state_covered(const TrilinosWrappers::MPI::Vector &)
  {
    return true;
  }



  template <int dim>
  std::vector<std::pair<std::string, double>>
  Term<dim>::statistics() const
  {
    return {};
  }



  template <int dim>
  std::map<types::global_dof_index, double>
  Term<dim>::surface_field(const std::string &) const
  {
    return {};
  }



  template <int dim>
  std::vector<std::string>
  Term<dim>::surface_fields() const
  {
    return {};
  }



  template <int dim>
  void
  Term<dim>::step_accepted(const TrilinosWrappers::MPI::Vector &,
                           const TrilinosWrappers::MPI::Vector &,
                           double)
  {
  }



  template <int dim>
  double
  Term<dim>::frequency_bound(const TrilinosWrappers::MPI::Vector &) const
  {
    return 0.;
  }



  template <int dim>
  bool
  Term<dim>::bounds_its_frequency() const
  {
    return false;
  }



  template <int dim>
  double
  Term<dim>::raise_mass(TrilinosWrappers::MPI::Vector &, const double) const
  {
    return 0.;
  }



  template <int dim>
  double
  Term<dim>::dissipated_energy() const
  {
    return 0.;
  }



  template <int dim>
  void
  Term<dim>::save_state(CheckpointRecord &, const std::string &) const
  {
  }



  template <int dim>
  void
  Term<dim>::load_state(const CheckpointRecord &, const std::string &)
  {
  }



  template <int dim>
  void
  Term<dim>::keep_law_of(const Term<dim> &)
  {
  }



  template class Term<2>;
  template class Term<3>;
} // namespace sulcus
