#ifndef capsule_fluid_fluid_output_h
#define capsule_fluid_fluid_output_h

#include <capsule/base/resumable.h>

namespace Capsule
{
  class Checkpoint;

  /**
   * A run's fluid fields for ParaView in the format of the fluid's kind:
   * the lattices' XDMF series (LatticeFluidOutput) or the adaptive mesh's
   * PVTU (AdaptiveFluidOutput), made by NodeCoupling::make_output() with
   * the indicator of the same kind, so that FrontTrackingSimulation does
   * not ask which fluid it has.
   */
  class FluidOutput : public Resumable
  {
  public:
    virtual ~FluidOutput() = default;

    /** One output of the fluid at its time with the indicator of its last
     * compute(). Collective. */
    virtual void
    write() = 0;

    /** The outputs written so far (entries "fluid_writer.*"), on the root. */
    void
    save(Checkpoint &checkpoint) const override = 0;

    /** Takes the outputs save() stored and rewrites the collection file.
     * Collective. */
    void
    load(const Checkpoint &checkpoint) override = 0;
  };
} // namespace Capsule

#endif
