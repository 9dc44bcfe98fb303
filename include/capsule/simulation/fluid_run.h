#ifndef capsule_simulation_fluid_run_h
#define capsule_simulation_fluid_run_h

#include <capsule/simulation/run_outcome.h>
#include <capsule/simulation/run_parameters.h>

#include <ostream>

namespace Capsule
{
  /**
   * Problem "fluid only": the imposed flow (or a driven channel) without a
   * capsule, advanced to the end time. A check of the fluid solver on a
   * user's own box and settings, and the place where its per-step numbers
   * are logged: every 'Log every' steps a progress line (step, time, CG
   * iterations and residual of the pressure, divergence left, time per
   * step, time left) and a row of fluid.csv. At the end the velocity
   * profile u(y) on the line x = z = 0 goes to profile.csv and the wall
   * time breakdown to the log. A NaN or an exploding velocity stops the run
   * with a message; what was written stays.
   */
  class FluidRun
  {
  public:
    explicit FluidRun(const RunParameters &parameters);

    /** finished, or failed if the run blew up. */
    RunOutcome
    run(std::ostream &log);

  private:
    const RunParameters &parameters;
  };
} // namespace Capsule

#endif
