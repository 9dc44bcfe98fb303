#ifndef capsule_fluid_adaptive_adaptive_fluid_output_h
#define capsule_fluid_adaptive_adaptive_fluid_output_h

#include <capsule/fluid/adaptive/adaptive_writer.h>
#include <capsule/fluid/fluid_output.h>

namespace Capsule
{
  class AdaptiveCapsuleIndicator;
  class AdaptiveFluidSolver;

  /**
   * The FluidOutput of an AdaptiveFluidSolver: its velocity and pressure and
   * the indicator through AdaptiveWriter's PVTU, every rank writing its
   * part.
   */
  class AdaptiveFluidOutput : public FluidOutput
  {
  public:
    /** For @p fluid and @p indicator (null without fluid output, see
     * NodeCoupling::make_output()); both must outlive this. */
    AdaptiveFluidOutput(const AdaptiveFluidSolver      &fluid,
                        const AdaptiveCapsuleIndicator *indicator,
                        const std::string              &folder,
                        const std::string              &file_base);

    void
    write() override;

    void
    save(Checkpoint &checkpoint) const override;

    void
    load(const Checkpoint &checkpoint) override;

  private:
    const AdaptiveFluidSolver      &fluid;
    const AdaptiveCapsuleIndicator *indicator;
    AdaptiveWriter                  writer;
  };
} // namespace Capsule

#endif
