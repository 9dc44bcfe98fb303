#include <capsule/fluid/adaptive/adaptive_capsule_indicator.h>

#include <deal.II/base/exceptions.h>

namespace Capsule
{
  AdaptiveCapsuleIndicator::AdaptiveCapsuleIndicator(
    AdaptiveFluidSolver    &fluid,
    const AdaptiveCoupling &weights)
    : fluid(fluid)
    , weights(weights)
    , indicator(fluid)
  {}



  void
  AdaptiveCapsuleIndicator::compute(const ShellMesh &mesh)
  {
    indicator_values = &indicator.compute(mesh, weights);
  }



  void
  AdaptiveCapsuleIndicator::set_material(const MaterialModel &material)
  {
    fluid.set_material(material, values());
  }



  const AdaptiveCapsuleIndicator::Vector &
  AdaptiveCapsuleIndicator::values() const
  {
    Assert(indicator_values != nullptr,
           dealii::ExcMessage("compute() has not been called"));
    return *indicator_values;
  }
} // namespace Capsule
