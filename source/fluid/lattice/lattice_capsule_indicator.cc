#include <capsule/fluid/lattice/lattice_capsule_indicator.h>

namespace Capsule
{
  LatticeCapsuleIndicator::LatticeCapsuleIndicator(
    LatticeFluidSolver   &fluid,
    const MarkerCoupling &vertices)
    : fluid(fluid)
    , vertices(vertices)
    , indicator(fluid.grid(), fluid.layout())
  {}



  void
  LatticeCapsuleIndicator::compute(const ShellMesh &mesh)
  {
    indicator.compute(mesh, vertices, indicator_values);
  }



  void
  LatticeCapsuleIndicator::set_material(const MaterialModel &material)
  {
    fluid.set_material(material, indicator_values);
  }



  const std::vector<double> &
  LatticeCapsuleIndicator::values() const
  {
    return indicator_values;
  }
} // namespace Capsule
