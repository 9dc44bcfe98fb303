#ifndef capsule_membrane_node_advection_h
#define capsule_membrane_node_advection_h

#include <capsule/base/checkpoint.h>
#include <capsule/base/option.h>

#include <Eigen/Dense>

#include <string>
#include <utility>

namespace Capsule
{
  /** 'Node advection': the time integrator of the membrane nodes. */
  enum class NodeAdvectionScheme
  {
    forward_euler,
    adams_bashforth_2
  };

  inline const OptionNames<NodeAdvectionScheme> &
  option_names(NodeAdvectionScheme)
  {
    static const OptionNames<NodeAdvectionScheme> names = {
      {NodeAdvectionScheme::forward_euler, "forward Euler"},
      {NodeAdvectionScheme::adams_bashforth_2, "Adams-Bashforth 2"}};
    return names;
  }

  /**
   * Moves the membrane nodes with the interpolated fluid velocity:
   * forward Euler as in the paper, or the second-order Adams-Bashforth
   * scheme X += dt (3/2 U^n - 1/2 U^(n-1)), which needs no second fluid
   * solve per step (a midpoint or Heun step would). The first
   * Adams-Bashforth step has no history and is a forward Euler step.
   */
  class NodeAdvection
  {
  public:
    explicit NodeAdvection(const Option<NodeAdvectionScheme> &scheme);

    /** X += dt * (scheme's combination of @p velocity and the last one)
     * for nodes [first, second) of @p nodes (one rank's capsules); the
     * history keeps all of @p velocity. */
    void
    advance(Eigen::Matrix3Xd                            &positions,
            const Eigen::Matrix3Xd                      &velocity,
            double                                       time_step,
            const std::pair<unsigned int, unsigned int> &nodes);

    /** Puts the state into @p checkpoint (entries named "advection.*"). */
    void
    save(Checkpoint &checkpoint) const;

    /** Restores the state saved by save(); throws if it does not fit. */
    void
    load(const Checkpoint &checkpoint);

  private:
    bool             second_order;
    bool             has_history = false;
    Eigen::Matrix3Xd previous_velocity;
  };
} // namespace Capsule

#endif
