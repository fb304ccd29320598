#include <sulcus/base/input_error.h>
#include <sulcus/simulator/checkpoint.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace sulcus
{
  namespace fs = std::filesystem;

  namespace
  {
    /** The complete checkpoints in @p folder, oldest first. */
    std::vector<fs::path>
    complete_checkpoints(const fs::path &folder)
    {
      std::vector<fs::path> found;
      std::error_code       error;
      for (const auto &entry : fs::directory_iterator(folder, error))
      {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && name.rfind("step-", 0) == 0
            && name.find('.') == std::string::npos
            && fs::exists(entry.path() / checkpoint_record_name))
          found.push_back(entry.path());
      }
      // Fixed-width step numbers sort as text.
      std::sort(found.begin(), found.end());
      return found;
    }
  } // namespace



  void
  CheckpointParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Steps between checkpoints",
                      "0",
                      Patterns::Integer(0),
                      "Write a checkpoint every this many accepted steps "
                      "(0: not by steps). A run continues from one with "
                      "`sulcus --resume DIR FILE.prm`.");
    prm.declare_entry("Seconds between checkpoints",
                      "0",
                      Patterns::Double(0.),
                      "Write a checkpoint each time this much wall time has "
                      "passed since the last one (0: not by time).");
    prm.declare_entry("Keep",
                      "2",
                      Patterns::Integer(1),
                      "How many of the newest checkpoints to keep in "
                      "<output directory>/checkpoints.");
    prm.leave_subsection();
  }



  void
  CheckpointParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    steps   = prm.get_integer("Steps between checkpoints");
    seconds = prm.get_double("Seconds between checkpoints");
    keep    = prm.get_integer("Keep");
    prm.leave_subsection();
  }



  CheckpointSchedule::CheckpointSchedule(const CheckpointParameters &parameters,
                                         const unsigned int stop_after_step)
      : prm(parameters)
      , stop_after(stop_after_step)
  {
  }



  bool
  CheckpointSchedule::due(const unsigned int step,
                          const double       wall_time,
                          const MPI_Comm     comm) const
  {
    if (stops_after(step) || (prm.steps > 0 && step % prm.steps == 0))
      return true;
    if (!(prm.seconds > 0.))
      return false;
    const double elapsed
      = Utilities::MPI::broadcast(comm, wall_time - last_written, 0);
    return elapsed >= prm.seconds;
  }



  bool
  CheckpointSchedule::stops_after(const unsigned int step) const
  {
    return stop_after > 0 && step == stop_after;
  }



  void
  CheckpointSchedule::written(const double wall_time)
  {
    last_written = wall_time;
  }



  const CheckpointParameters &
  CheckpointSchedule::parameters() const
  {
    return prm;
  }



  std::string
  checkpoint_directory(const std::string &output_directory,
                       const unsigned int step)
  {
    std::string number = std::to_string(step);
    number.insert(0, number.size() < 6 ? 6 - number.size() : 0, '0');
    return output_directory + "/checkpoints/step-" + number;
  }



  void
  commit_checkpoint(const std::string &partial,
                    const std::string &final,
                    const unsigned int keep)
  {
    fs::remove_all(final);
    fs::rename(partial, final);
    const auto complete = complete_checkpoints(fs::path(final).parent_path());
    for (std::size_t i = 0; i + keep < complete.size(); ++i)
      fs::remove_all(complete[i]);
  }



  std::string
  find_checkpoint(const std::string &path)
  {
    const fs::path given(path);
    if (fs::exists(given / checkpoint_record_name))
      return given.string();
    const auto complete = complete_checkpoints(given / "checkpoints");
    if (complete.empty())
      throw InputError("<command line>",
                       0,
                       "--resume " + path
                         + ": no complete checkpoint there (a folder with "
                         + checkpoint_record_name + ", or checkpoints/step-N "
                         + "folders)");
    return complete.back().string();
  }
} // namespace sulcus
