#ifndef capsule_base_stop_request_h
#define capsule_base_stop_request_h

namespace Capsule
{
  /**
   * SIGINT and SIGTERM, turned into a request that a long loop checks
   * between steps: while an object of this class lives, the handlers only
   * record the signal, so the step in progress finishes, the loop can
   * write a checkpoint and stop cleanly. The previous handlers come back
   * when the object is destroyed. A second signal while a request is
   * pending ends the process at once, as the default would.
   */
  class StopRequest
  {
  public:
    StopRequest();
    ~StopRequest();

    StopRequest(const StopRequest &) = delete;
    StopRequest &
    operator=(const StopRequest &) = delete;

    /** The signal received (SIGINT or SIGTERM), or 0. */
    static int
    signal();

    /** "SIGINT", "SIGTERM" or "no signal" for the number @p signal, which
     * may have been received on another rank. */
    static const char *
    name(int signal);
  };
} // namespace Capsule

#endif
