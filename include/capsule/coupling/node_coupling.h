#ifndef capsule_coupling_node_coupling_h
#define capsule_coupling_node_coupling_h

#include <capsule/coupling/capsule_indicator.h>

#include <Eigen/Core>

#include <memory>

namespace Capsule
{
  class FluidSolver;
  class Kernel;

  /**
   * The kernel coupling between the membrane nodes and the points where a
   * FluidSolver keeps its force and velocity (paper eq. 10): the lattice's
   * (VelocityCoupling) or an adaptive mesh's finest vertices
   * (AdaptiveNodeCoupling). FrontTrackingCoupling calls update() once per
   * step, then spread() and interpolate() with its weights.
   */
  class NodeCoupling
  {
  public:
    /** The coupling for the kind of @p fluid, which must outlive it. */
    static std::unique_ptr<NodeCoupling>
    create(FluidSolver &fluid, const Kernel &kernel);

    virtual ~NodeCoupling() = default;

    /** Stencils and weights for @p positions; throws std::runtime_error
     * naming the node if a stencil reaches a wall or unresolved mesh.
     * @p with_vertices: the weights of vertices() are needed too (the
     * indicator's spreading). */
    virtual void
    update(const Eigen::Matrix3Xd &positions, bool with_vertices) = 0;

    /** Resets the fluid's force to its body force and adds the spread
     * nodal @p forces. */
    virtual void
    spread(const Eigen::Matrix3Xd &forces) = 0;

    /** The fluid's velocity at the nodes (on every rank). */
    virtual void
    interpolate(Eigen::Matrix3Xd &velocities) const = 0;

    /** The indicator function on the fluid's points, spread with this
     * coupling's weights (which must outlive it). */
    virtual std::unique_ptr<CapsuleIndicator>
    make_indicator() = 0;
  };
} // namespace Capsule

#endif
