#include <capsule/fluid/adaptive/adaptive_node_coupling.h>
#include <capsule/coupling/node_coupling.h>
#include <capsule/fluid/lattice/velocity_coupling.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>

namespace Capsule
{
  std::unique_ptr<NodeCoupling>
  NodeCoupling::create(FluidSolver &fluid, const Kernel &kernel)
  {
    if (auto *adaptive = dynamic_cast<AdaptiveFluidSolver *>(&fluid))
      return std::make_unique<AdaptiveNodeCoupling>(*adaptive, kernel);
    return std::make_unique<VelocityCoupling>(
      dynamic_cast<LatticeFluidSolver &>(fluid), kernel);
  }
} // namespace Capsule
