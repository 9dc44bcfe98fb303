#ifndef capsule_simulation_membrane_stretch_h
#define capsule_simulation_membrane_stretch_h

#include <capsule/simulation/run_outcome.h>
#include <capsule/simulation/run_parameters.h>

#include <ostream>
#include <vector>

namespace Capsule
{
  /**
   * The optical-tweezers stretch of a capsule or red cell, without fluid:
   * two opposite forces +-F on the node patches within half the contact
   * diameter of the membrane's extreme points in x, along the line through
   * the patches' centroids (e_x on a symmetric mesh; the pair is free of
   * torque on any mesh), spread by nodal area so that the traction and not
   * the node count is fixed under refinement. The equilibrium is found by
   * MembraneRelaxation at fixed volume for each force in turn, each starting
   * from the last one. The cell's inner fluid makes the volume constant in the
   * experiment (Mills et al. 2004).
   *
   * Output in the output folder: stretch.csv (one row per force: axial and
   * transverse diameters, volume, area, inner pressure, iterations) and
   * stretch_NNNN.vtu, stretch.pvd (the "time" is the force).
   */
  class MembraneStretch
  {
  public:
    /** One row of stretch.csv; lengths in units of R, forces of G_s R. */
    struct Row
    {
      double       force;
      double       axial, transverse, thickness; ///< extents in x, y, z
      double       volume_ratio, area_ratio;
      double       pressure; ///< the volume's multiplier, units G_s/R
      double       residual; ///< the largest nodal force density left
      unsigned int iterations;
    };

    explicit MembraneStretch(const RunParameters &parameters);

    /** Every force in turn; writes the files (rank 0 only under MPI) and a
     * line per force to @p log. A force whose relaxation does not reach
     * the tolerance ends the run as failed, the rows before it kept. */
    RunOutcome
    run(std::ostream &log);

    const std::vector<Row> &
    results() const;

  private:
    /** Writes stretch.csv with the rows so far. */
    void
    write_table() const;

    const RunParameters &parameters;
    std::vector<Row>     rows;
  };
} // namespace Capsule

#endif
