#ifndef sulcus_postprocess_postprocessor_list_h
#define sulcus_postprocess_postprocessor_list_h

#include <sulcus/output/statistics.h>
#include <sulcus/postprocess/postprocessor.h>

#include <memory>
#include <vector>

namespace sulcus
{
  /**
   * Every registered postprocessor that is enabled in the run, in the
   * order of their positions; after each step it runs those that are due
   * and writes their columns as one row of statistics.csv.
   */
  template <int dim>
  class PostprocessorList
  {
  public:
    /** Declare the parameters of every registered postprocessor. */
    static void
    declare_parameters(ParameterHandler &prm);

    /** Create and parse all registered postprocessors. */
    explicit PostprocessorList(ParameterHandler &prm);

    /** Keep the enabled ones for the stage that @p access describes. */
    void
    initialize(PostprocessAccess<dim> &access);

    /**
     * Run the postprocessors due for @p info; returns the row they filled
     * (empty if none computes statistics), which is also written to
     * @p statistics.
     */
    StatisticsRow
    execute(PostprocessAccess<dim> &access,
            const StepInfo         &info,
            Statistics             &statistics);

    /** Every postprocessor's state, under "postprocessor.<name>.". */
    void
    save_state(CheckpointRecord &record) const;

    void
    load_state(const CheckpointRecord &record);

  private:
    std::vector<std::unique_ptr<Postprocessor<dim>>> list;
    /** The registered name of each entry of list. */
    std::vector<std::string> names;
  };
} // namespace sulcus

#endif
