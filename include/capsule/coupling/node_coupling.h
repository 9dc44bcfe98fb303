#ifndef capsule_coupling_node_coupling_h
#define capsule_coupling_node_coupling_h

#include <capsule/coupling/capsule_indicator.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <utility>

namespace Capsule
{
  class FluidOutput;

  /**
   * The kernel coupling between the membrane nodes and the points where a
   * FluidSolver keeps its force and velocity (paper eq. 10): the lattice's
   * (VelocityCoupling) or an adaptive mesh's finest vertices
   * (AdaptiveNodeCoupling), made by FluidSolver::make_coupling(); it makes
   * the indicator and the fluid output of the same kind.
   * FrontTrackingCoupling calls update() once per step, then spread() and
   * interpolate() with its weights.
   */
  class NodeCoupling
  {
  public:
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

    /** The fluid's velocity at nodes [first, second) of @p nodes, the
     * nodes this rank moves; @p velocities is sized 3 x nodes. A coupling
     * whose interpolation is collective (the adaptive mesh's, each rank
     * evaluating in its own cells) computes every node on every rank. */
    virtual void
    interpolate(Eigen::Matrix3Xd                            &velocities,
                const std::pair<unsigned int, unsigned int> &nodes) const = 0;

    /** The indicator function on the fluid's points, spread with this
     * coupling's weights (which must outlive it). */
    virtual std::unique_ptr<CapsuleIndicator>
    make_indicator() = 0;

    /** The fluid's output as @p folder/@p file_base.*, with the values of
     * the indicator make_indicator() made (which must outlive it; without
     * one, write() must not be called). */
    virtual std::unique_ptr<FluidOutput>
    make_output(const std::string &folder,
                const std::string &file_base) const = 0;
  };
} // namespace Capsule

#endif
