#include <capsule/fluid/adaptive/adaptive_capsule_indicator.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/adaptive/adaptive_fluid_output.h>

namespace Capsule
{
  AdaptiveFluidOutput::AdaptiveFluidOutput(
    const AdaptiveFluidSolver      &fluid,
    const AdaptiveCapsuleIndicator *indicator,
    const std::string              &folder,
    const std::string              &file_base)
    : fluid(fluid)
    , indicator(indicator)
    , writer(folder, file_base)
  {}



  void
  AdaptiveFluidOutput::write()
  {
    writer.write(fluid.stepper(), fluid.grid(), &indicator->values());
  }



  void
  AdaptiveFluidOutput::save(Checkpoint &checkpoint) const
  {
    writer.save(checkpoint);
  }



  void
  AdaptiveFluidOutput::load(const Checkpoint &checkpoint)
  {
    writer.load(checkpoint, fluid.get_communicator());
  }
} // namespace Capsule
