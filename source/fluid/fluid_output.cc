#include <capsule/fluid/adaptive/adaptive_capsule_indicator.h>
#include <capsule/fluid/lattice/lattice_capsule_indicator.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>
#include <capsule/fluid/adaptive/adaptive_fluid_output.h>
#include <capsule/fluid/fluid_output.h>
#include <capsule/fluid/lattice/lattice_fluid_output.h>

namespace Capsule
{
  std::unique_ptr<FluidOutput>
  FluidOutput::create(const FluidSolver      &fluid,
                      const CapsuleIndicator *indicator,
                      const std::string      &folder,
                      const std::string      &file_base)
  {
    // The indicator is the one of the fluid's coupling, so of its kind.
    if (const auto *adaptive =
          dynamic_cast<const AdaptiveFluidSolver *>(&fluid))
      return std::make_unique<AdaptiveFluidOutput>(
        *adaptive,
        dynamic_cast<const AdaptiveCapsuleIndicator *>(indicator),
        folder,
        file_base);
    return std::make_unique<LatticeFluidOutput>(
      dynamic_cast<const LatticeFluidSolver &>(fluid),
      dynamic_cast<const LatticeCapsuleIndicator *>(indicator),
      folder,
      file_base);
  }
} // namespace Capsule
