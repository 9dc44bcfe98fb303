#ifndef capsule_fluid_lattice_lattice_capsule_indicator_h
#define capsule_fluid_lattice_lattice_capsule_indicator_h

#include <capsule/coupling/capsule_indicator.h>
#include <capsule/fluid/lattice/indicator_function.h>
#include <capsule/coupling/marker_coupling.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>

#include <vector>

namespace Capsule
{
  /**
   * The CapsuleIndicator of a LatticeFluidSolver: IndicatorFunction on the
   * lattice's vertices, spread with the vertex weights of its
   * VelocityCoupling.
   */
  class LatticeCapsuleIndicator : public CapsuleIndicator
  {
  public:
    /** For @p fluid and the vertex weights @p vertices of its coupling;
     * both must outlive this. */
    LatticeCapsuleIndicator(LatticeFluidSolver   &fluid,
                            const MarkerCoupling &vertices);

    void
    compute(const ShellMesh &mesh) override;

    void
    set_material(const MaterialModel &material) override;

    /** I of the last compute() on the points of the fluid's layout(). */
    const std::vector<double> &
    values() const;

  private:
    LatticeFluidSolver   &fluid;
    const MarkerCoupling &vertices;
    IndicatorFunction     indicator;
    std::vector<double>   indicator_values;
  };
} // namespace Capsule

#endif
