#ifndef capsule_fluid_adaptive_adaptive_node_coupling_h
#define capsule_fluid_adaptive_adaptive_node_coupling_h

#include <capsule/coupling/node_coupling.h>
#include <capsule/fluid/adaptive/adaptive_coupling.h>
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>

namespace Capsule
{
  class AdaptiveCapsuleIndicator;

  /**
   * The NodeCoupling of an AdaptiveFluidSolver: AdaptiveCoupling on its
   * finest vertices, into its force and from its velocity. The stencils
   * are looked up in the grid's index at every update (the DoFs change
   * with a re-mesh); whether every stencil vertex exists is proven once
   * per mesh, since between re-meshes the band's margin guarantees it.
   */
  class AdaptiveNodeCoupling : public NodeCoupling
  {
  public:
    /** Couples to @p fluid, which must outlive this. */
    AdaptiveNodeCoupling(AdaptiveFluidSolver &fluid, const Kernel &kernel);

    void
    update(const Eigen::Matrix3Xd &positions, bool with_vertices) override;

    void
    spread(const Eigen::Matrix3Xd &forces) override;

    /** Every node, whatever @p nodes: collective (each rank evaluates in
     * its own cells). */
    void
    interpolate(
      Eigen::Matrix3Xd                            &velocities,
      const std::pair<unsigned int, unsigned int> &nodes) const override;

    /** The weights of the last update(), which the indicator spreads
     * with. */
    const AdaptiveCoupling &
    weights() const;

    /** An AdaptiveCapsuleIndicator with weights(). */
    std::unique_ptr<CapsuleIndicator>
    make_indicator() override;

    /** An AdaptiveFluidOutput. */
    std::unique_ptr<FluidOutput>
    make_output(const std::string &folder,
                const std::string &file_base) const override;

  private:
    AdaptiveFluidSolver &fluid;
    /** The one make_indicator() made, for the output (not owned). */
    const AdaptiveCapsuleIndicator *indicator = nullptr;
    AdaptiveCoupling                coupling;
    /** The fluid's mesh_changes() at the last proven update (none yet: -1). */
    long long proven_mesh = -1;
  };
} // namespace Capsule

#endif
