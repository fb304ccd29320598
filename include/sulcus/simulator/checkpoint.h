#ifndef sulcus_simulator_checkpoint_h
#define sulcus_simulator_checkpoint_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * `subsection Checkpoint`: how often a run saves what it needs to be
   * continued (`sulcus --resume DIR`), and how many checkpoints it keeps.
   */
  struct CheckpointParameters
  {
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    /** Accepted steps between checkpoints (0: not by steps). */
    unsigned int steps = 0;
    /** Wall-clock seconds between checkpoints (0: not by time). */
    double seconds = 0.;
    /** The newest checkpoints kept; older ones are deleted. */
    unsigned int keep = 2;
  };

  /**
   * When a run writes a checkpoint: every CheckpointParameters::steps
   * accepted steps, each time CheckpointParameters::seconds of wall time
   * have passed since the last one (measured on rank 0, so that all ranks
   * decide alike), and at the step of `--stop-after-step`, after which the
   * run stops.
   */
  class CheckpointSchedule
  {
  public:
    CheckpointSchedule(const CheckpointParameters &parameters,
                       unsigned int                stop_after_step);

    /** Whether to write one after accepted @p step (collective). */
    bool
    due(unsigned int step, double wall_time, MPI_Comm comm) const;

    /** Whether the run stops after @p step. */
    bool
    stops_after(unsigned int step) const;

    /** A checkpoint was written at @p wall_time. */
    void
    written(double wall_time);

    const CheckpointParameters &
    parameters() const;

  private:
    CheckpointParameters prm;
    unsigned int         stop_after   = 0;
    double               last_written = 0.;
  };

  /**
   * Where checkpoint files go: @p output_directory/checkpoints/step-NNNNNN
   * for accepted step @p step, written first under the same name with
   * ".partial" appended and renamed when complete (commit_checkpoint()), so
   * that a run killed while writing leaves the previous one usable.
   */
  std::string
  checkpoint_directory(const std::string &output_directory, unsigned int step);

  /**
   * Rename the finished @p partial to @p final (rank 0), then delete all
   * but the newest @p keep complete checkpoints beside it.
   */
  void
  commit_checkpoint(const std::string &partial,
                    const std::string &final,
                    unsigned int       keep);

  /**
   * The checkpoint to resume from: @p path itself if it is one (it holds
   * the record file), else the newest complete one in its checkpoints/
   * folder; an InputError on the command line if there is none.
   */
  std::string
  find_checkpoint(const std::string &path);

  /** The name of the record file inside a checkpoint directory. */
  inline constexpr char checkpoint_record_name[] = "record.txt";
} // namespace sulcus

#endif
