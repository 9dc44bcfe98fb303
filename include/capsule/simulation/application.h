#ifndef capsule_simulation_application_h
#define capsule_simulation_application_h

#include <ostream>

namespace Capsule
{
  /**
   * The command line of capsule-ft: --help, --print-parameters [FILE], or a
   * parameter file to run. Every input problem is reported as one message
   * on @p err with a non-zero return value, before any work starts. Kept out
   * of main() so that the tests can drive it in-process.
   */
  class Application
  {
  public:
    /** Returns the process exit code: 0 success, 1 a run that failed, 2
     * bad input or usage. */
    static int
    run(int argc, char **argv, std::ostream &out, std::ostream &err);
  };
} // namespace Capsule

#endif
