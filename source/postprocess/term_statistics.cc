#include <sulcus/model/model.h>
#include <sulcus/postprocess/postprocessor.h>

namespace sulcus
{
  /**
   * The statistics the model terms keep of the last assembly (for the
   * self-contact: `contact_pairs`, `contact_energy`, `max_penetration`,
   * `max_relative_penetration`), as columns of statistics.csv.
   */
  template <int dim>
  class TermStatistics : public StatisticsPostprocessor<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      StatisticsPostprocessor<dim>::declare_cadence(
        prm, "Term statistics", "the statistics of the model terms");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      this->parse_cadence(prm, "Term statistics");
    }

    void
    execute(PostprocessAccess<dim> &access,
            const StepInfo &,
            StatisticsRow &row) override
    {
      for (const auto &term : access.model.terms())
        for (const auto &[column, value] : term->statistics())
          row[column] = value;
    }
  };
} // namespace sulcus

SULCUS_REGISTER_POSTPROCESSOR(sulcus::TermStatistics,
                              "term statistics",
                              "statistics of the model terms (contact).",
                              35)
