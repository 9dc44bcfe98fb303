#include <capsule/coupling/adaptive_node_coupling.h>
#include <capsule/coupling/node_coupling.h>
#include <capsule/coupling/velocity_coupling.h>
#include <capsule/fluid/adaptive_fluid_solver.h>
#include <capsule/fluid/lattice_fluid_solver.h>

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
