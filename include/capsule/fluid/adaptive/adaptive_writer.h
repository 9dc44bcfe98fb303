#ifndef capsule_fluid_adaptive_adaptive_writer_h
#define capsule_fluid_adaptive_adaptive_writer_h

#include <capsule/base/checkpoint.h>
#include <capsule/fluid/adaptive/adaptive_stepper.h>

#include <string>
#include <utility>
#include <vector>

namespace Capsule
{
  /**
   * Writes the fluid on an adaptive mesh for ParaView through deal.II's
   * DataOut: per output one VTU per rank and a PVTU record, with the
   * velocity, pressure (and the indicator) at the vertices and, per cell, its
   * refinement level and owning rank, so the band that follows the membrane
   * shows; FILE_BASE.pvd collects the outputs with their times. Collective.
   */
  class AdaptiveWriter
  {
  public:
    AdaptiveWriter(const std::string &folder, const std::string &file_base);

    /** One output of @p fluid at its time, with the @p indicator when
     * given; returns the PVTU file name. */
    std::string
    write(const AdaptiveStepper         &fluid,
          const AdaptiveGrid            &grid,
          const AdaptiveStepper::Vector *indicator = nullptr);

    /** The outputs written so far (their times), for a resumed run. */
    void
    save(Checkpoint &checkpoint) const;

    /** Takes the outputs save() stored, on every rank of @p comm (each
     * numbers its own pieces), and writes FILE_BASE.pvd with them on the
     * root. */
    void
    load(const Checkpoint &checkpoint, MPI_Comm comm);

  private:
    /** FILE_BASE.pvd with every output so far. */
    void
    write_collection() const;

    std::string                                 folder, file_base;
    std::vector<std::pair<double, std::string>> written;
  };
} // namespace Capsule

#endif
