#ifndef capsule_fluid_fluid_output_h
#define capsule_fluid_fluid_output_h

#include <capsule/base/checkpoint.h>

#include <memory>
#include <string>

namespace Capsule
{
  class CapsuleIndicator;
  class FluidSolver;

  /**
   * A run's fluid fields for ParaView in the format of the fluid's kind:
   * the lattices' XDMF series (LatticeFluidOutput) or the adaptive mesh's
   * PVTU (AdaptiveFluidOutput). create() is the one place that asks which
   * fluid a run has, as NodeCoupling::create() is for the coupling, so that
   * FrontTrackingSimulation does not.
   */
  class FluidOutput
  {
  public:
    /** The output of @p fluid's kind as @p folder/@p file_base.*, with the
     * values of @p indicator, which the NodeCoupling of @p fluid made (null
     * without fluid output: then write() must not be called); both must
     * outlive it. */
    static std::unique_ptr<FluidOutput>
    create(const FluidSolver      &fluid,
           const CapsuleIndicator *indicator,
           const std::string      &folder,
           const std::string      &file_base);

    virtual ~FluidOutput() = default;

    /** One output of the fluid at its time with the indicator of its last
     * compute(). Collective. */
    virtual void
    write() = 0;

    /** The outputs written so far (entries "fluid_writer.*"), on the root. */
    virtual void
    save(Checkpoint &checkpoint) const = 0;

    /** Takes the outputs save() stored and rewrites the collection file.
     * Collective. */
    virtual void
    load(const Checkpoint &checkpoint) = 0;
  };
} // namespace Capsule

#endif
