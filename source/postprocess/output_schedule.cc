#include <deal.II/base/utilities.h>

#include <sulcus/postprocess/output_schedule.h>

namespace sulcus
{
  void
  OutputSchedule::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Interval",
                      "0.1",
                      dealii::Patterns::Double(0.),
                      "Write the solution and the surface each time t "
                      "passes a multiple of this (0: only at the end).");
    prm.leave_subsection();
  }



  void
  OutputSchedule::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    interval = prm.get_double("Interval");
    prm.leave_subsection();
    next = interval;
  }



  bool
  OutputSchedule::due(const StepInfo &info) const
  {
    if (info.final)
      return true;
    if (!(interval > 0.) || info.last_step)
      return false;
    return info.step == 0 || info.t >= next - 1e-12;
  }



  std::string
  OutputSchedule::next_counter(const StepInfo &info)
  {
    if (!info.final && info.step > 0)
      while (next <= info.t + 1e-12)
        next += interval;
    return dealii::Utilities::int_to_string(counter++, 5);
  }



  void
  OutputSchedule::save_state(CheckpointRecord  &record,
                             const std::string &prefix) const
  {
    record.set(prefix + "next", next);
    record.set(prefix + "counter", counter);
  }



  void
  OutputSchedule::load_state(const CheckpointRecord &record,
                             const std::string      &prefix)
  {
    next    = record.number(prefix + "next");
    counter = record.count(prefix + "counter");
  }
} // namespace sulcus
