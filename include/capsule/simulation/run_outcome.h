#ifndef capsule_simulation_run_outcome_h
#define capsule_simulation_run_outcome_h

namespace Capsule
{
  /** How a problem's run() ended; Application turns it into the exit
   * code. */
  enum class RunOutcome
  {
    /** The end time (or the last amplitude) was reached. */
    finished,
    /** The run became unstable or a solve failed (see the log). */
    failed,
    /** SIGINT or SIGTERM: a checkpoint was written. */
    interrupted
  };
} // namespace Capsule

#endif
