#include <deal.II/base/mpi.h>

#include <sulcus/model/discretisation.h>
#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  /**
   * The number of pairs of faces of the deformed outer surface that touch
   * or cross without sharing a vertex (column `self_intersections`), and a
   * note in the log when the surface first touches itself and, at the end,
   * if it never did.
   */
  template <int dim>
  class SelfIntersections : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm,
        "Self-intersections",
        "the number of crossing face pairs of the outer surface");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Self-intersections");
    }

    bool
    due(const StepInfo &info) const override
    {
      return info.final ? !info.failed && this->every > 0
                        : StatisticsPostprocessor<dim>::due(info);
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            StatisticsRow          &row) override
    {
      if (info.final)
      {
        if (!touched)
          access.pcout << "note: no crossing faces of the outer surface up "
                          "to t = "
                       << info.t << std::endl;
        return;
      }
      TimerOutput::Scope scope(access.timer, "statistics");
      const MPI_Comm     comm     = access.discretisation.comm;
      const auto        &surface  = access.surface();
      unsigned int       contacts = 0;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        contacts = surface.count_self_intersections();
      contacts                  = Utilities::MPI::broadcast(comm, contacts, 0);
      row["self_intersections"] = contacts;
      if (contacts > 0 && !touched)
      {
        touched = true;
        access.pcout << "note: the outer surface crosses itself first at t = "
                     << info.t << " (" << contacts << " crossing face pairs; "
                     << (access.model.has_term("self-contact")
                           ? "the contact penalty did not keep it apart"
                           : "contact is not modelled")
                     << ")" << std::endl;
      }
    }

    void
    save_state(CheckpointRecord  &record,
               const std::string &prefix) const override
    {
      record.set(prefix + "touched", touched ? 1. : 0.);
    }

    void
    load_state(const CheckpointRecord &record,
               const std::string      &prefix) override
    {
      touched = record.count(prefix + "touched") > 0;
    }

  private:
    bool touched = false;
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::SelfIntersections,
                              "self-intersections",
                              "crossing face pairs of the outer surface.",
                              30)
