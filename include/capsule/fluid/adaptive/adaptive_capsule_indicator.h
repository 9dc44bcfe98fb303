#ifndef capsule_fluid_adaptive_adaptive_capsule_indicator_h
#define capsule_fluid_adaptive_adaptive_capsule_indicator_h

#include <capsule/fluid/adaptive/adaptive_coupling.h>
#include <capsule/fluid/adaptive/adaptive_indicator.h>
#include <capsule/coupling/capsule_indicator.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>

namespace Capsule
{
  /**
   * The CapsuleIndicator of an AdaptiveFluidSolver: AdaptiveIndicator on
   * its DoFs, spread with the finest-vertex weights of its
   * AdaptiveNodeCoupling.
   */
  class AdaptiveCapsuleIndicator : public CapsuleIndicator
  {
  public:
    using Vector = AdaptiveIndicator::Vector;

    /** For @p fluid and the weights @p weights of its coupling; both must
     * outlive this. */
    AdaptiveCapsuleIndicator(AdaptiveFluidSolver    &fluid,
                             const AdaptiveCoupling &weights);

    void
    compute(const ShellMesh &mesh) override;

    void
    set_material(const MaterialModel &material) override;

    /** I of the last compute() on the owned DoFs. */
    const Vector &
    values() const;

  private:
    AdaptiveFluidSolver    &fluid;
    const AdaptiveCoupling &weights;
    AdaptiveIndicator       indicator;
    /** The result of the last compute() (held by indicator). */
    const Vector *indicator_values = nullptr;
  };
} // namespace Capsule

#endif
