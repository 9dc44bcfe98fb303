#ifndef capsule_simulation_membrane_demo_h
#define capsule_simulation_membrane_demo_h

#include <capsule/simulation/run_outcome.h>
#include <capsule/simulation/run_parameters.h>

#include <ostream>
#include <vector>

namespace Capsule
{
  /**
   * The membrane without fluid: the reference capsule is deformed by a
   * prescribed linear map at a list of amplitudes, and for each the shape
   * diagnostics, the tensions and the elastic energy are recorded. It shows
   * the membrane mechanics at work before the fluid exists, and since a
   * linear map takes a sphere to a known ellipsoid, its numbers can be
   * checked exactly.
   *
   * Output in the output folder: deformation.csv (one row per amplitude),
   * membrane_NNNN.vtu and membrane.pvd (ParaView; the "time" is the
   * amplitude).
   */
  class MembraneDemo
  {
  public:
    /** One row of deformation.csv. */
    struct Row
    {
      double amplitude;
      double taylor_deformation, theta_over_pi;
      double L, B, W;
      double volume_ratio, area_ratio, ellipsoid_area_ratio;
      double tau_min, tau_max; ///< in units of the modulus
      double compressive_area_fraction;
      double energy; ///< in units of modulus R^2
    };

    explicit MembraneDemo(const RunParameters &parameters);

    /** Runs every amplitude, writes the files (rank 0 only under MPI) and
     * prints a table to @p log; finished. */
    RunOutcome
    run(std::ostream &log);

    const std::vector<Row> &
    results() const;

  private:
    const RunParameters &parameters;
    std::vector<Row>     rows;
  };
} // namespace Capsule

#endif
