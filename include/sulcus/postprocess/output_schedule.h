#ifndef sulcus_postprocess_output_schedule_h
#define sulcus_postprocess_output_schedule_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/postprocess/postprocessor.h>

#include <string>

namespace sulcus
{
  /**
   * When the file outputs are written (`Output/Interval`): at the initial
   * state and each time t passes a multiple of the interval (not at the
   * last step, which is written as the final state), and at the end of a
   * stage. Every output postprocessor keeps one, so that all of them write
   * at the same times and number their files alike (NNNNN).
   */
  class OutputSchedule
  {
  public:
    /** Declare `Output/Interval`. */
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Whether to write for @p info. */
    bool
    due(const StepInfo &info) const;

    /** The number of the next file, "NNNNN"; counts it as written. */
    std::string
    next_counter(const StepInfo &info);

    /** The next output time and file number, under @p prefix. */
    void
    save_state(CheckpointRecord &record, const std::string &prefix) const;

    void
    load_state(const CheckpointRecord &record, const std::string &prefix);

  private:
    double       interval = 0.1;
    double       next     = 0.;
    unsigned int counter  = 0;
  };



  /**
   * A postprocessor that writes files at the output times of its
   * OutputSchedule, if its flag `Output/<flag>` is set: what the surface
   * and the solution output share.
   */
  template <int dim>
  class FileOutput : public Postprocessor<dim>
  {
  public:
    bool
    enabled(PostprocessAccess<dim> &) const override
    {
      return write;
    }

    bool
    due(const StepInfo &info) const override
    {
      return schedule.due(info);
    }

  protected:
    /** Declare `Output/<flag>` (a Bool, default true). */
    static void
    declare_flag(dealii::ParameterHandler &prm,
                 const std::string        &flag,
                 const std::string        &documentation)
    {
      prm.enter_subsection("Output");
      prm.declare_entry(flag, "true", dealii::Patterns::Bool(), documentation);
      prm.leave_subsection();
    }

    /** Parse the schedule and `Output/<flag>`. */
    void
    parse_flag(dealii::ParameterHandler &prm, const std::string &flag)
    {
      schedule.parse_parameters(prm);
      prm.enter_subsection("Output");
      write = prm.get_bool(flag);
      prm.leave_subsection();
    }

    void
    save_state(CheckpointRecord  &record,
               const std::string &prefix) const override
    {
      schedule.save_state(record, prefix);
    }

    void
    load_state(const CheckpointRecord &record,
               const std::string      &prefix) override
    {
      schedule.load_state(record, prefix);
    }

    OutputSchedule schedule;
    bool           write = true;
  };
} // namespace sulcus

#endif
