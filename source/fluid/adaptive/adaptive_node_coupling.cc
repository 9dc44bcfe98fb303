#include <capsule/fluid/adaptive/adaptive_capsule_indicator.h>
#include <capsule/fluid/adaptive/adaptive_fluid_output.h>
#include <capsule/fluid/adaptive/adaptive_node_coupling.h>

namespace Capsule
{
  AdaptiveNodeCoupling::AdaptiveNodeCoupling(AdaptiveFluidSolver &fluid,
                                             const Kernel        &kernel)
    : fluid(fluid)
    , coupling(fluid.grid(), kernel)
  {}



  void
  AdaptiveNodeCoupling::update(const Eigen::Matrix3Xd &positions, bool)
  {
    const bool prove = proven_mesh != fluid.mesh_changes();
    coupling.update(positions, prove);
    proven_mesh = fluid.mesh_changes();
  }



  void
  AdaptiveNodeCoupling::spread(const Eigen::Matrix3Xd &forces)
  {
    coupling.spread(forces, fluid.reset_force());
  }



  void
  AdaptiveNodeCoupling::interpolate(
    Eigen::Matrix3Xd &velocities,
    const std::pair<unsigned int, unsigned int> &) const
  {
    coupling.interpolate(fluid.stepper().velocity_field(), velocities);
  }



  const AdaptiveCoupling &
  AdaptiveNodeCoupling::weights() const
  {
    return coupling;
  }



  std::unique_ptr<CapsuleIndicator>
  AdaptiveNodeCoupling::make_indicator()
  {
    auto made = std::make_unique<AdaptiveCapsuleIndicator>(fluid, coupling);
    indicator = made.get();
    return made;
  }



  std::unique_ptr<FluidOutput>
  AdaptiveNodeCoupling::make_output(const std::string &folder,
                                    const std::string &file_base) const
  {
    return std::make_unique<AdaptiveFluidOutput>(fluid,
                                                 indicator,
                                                 folder,
                                                 file_base);
  }
} // namespace Capsule
