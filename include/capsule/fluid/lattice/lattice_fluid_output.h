#ifndef capsule_fluid_lattice_lattice_fluid_output_h
#define capsule_fluid_lattice_lattice_fluid_output_h

#include <capsule/fluid/fluid_output.h>
#include <capsule/fluid/lattice/fluid_writer.h>

namespace Capsule
{
  class LatticeCapsuleIndicator;
  class LatticeFluidSolver;

  /**
   * The FluidOutput of a LatticeFluidSolver: its output fields (with the
   * staggered grid's cell fields) and the indicator on its layout() through
   * FluidWriter's XDMF series, written by the root, which holds the fields.
   */
  class LatticeFluidOutput : public FluidOutput
  {
  public:
    /** For @p fluid and @p indicator (null without fluid output, see
     * NodeCoupling::make_output()); both must outlive this. */
    LatticeFluidOutput(const LatticeFluidSolver      &fluid,
                       const LatticeCapsuleIndicator *indicator,
                       const std::string             &folder,
                       const std::string             &file_base);

    void
    write() override;

    void
    save(Checkpoint &checkpoint) const override;

    void
    load(const Checkpoint &checkpoint) override;

  private:
    const LatticeFluidSolver      &fluid;
    const LatticeCapsuleIndicator *indicator;
    const bool                     root;
    FluidWriter                    writer;
  };
} // namespace Capsule

#endif
