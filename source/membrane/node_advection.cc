#include <capsule/membrane/node_advection.h>

#include <stdexcept>

namespace Capsule
{
  NodeAdvection::NodeAdvection(const Option<NodeAdvectionScheme> &scheme)
    : second_order(scheme == NodeAdvectionScheme::adams_bashforth_2)
  {}



  void
  NodeAdvection::advance(Eigen::Matrix3Xd                            &positions,
                         const Eigen::Matrix3Xd                      &velocity,
                         const double                                 time_step,
                         const std::pair<unsigned int, unsigned int> &nodes)
  {
    const Eigen::Index first = nodes.first, n = nodes.second - nodes.first;
    if (second_order && has_history)
      positions.middleCols(first, n) +=
        time_step * (1.5 * velocity.middleCols(first, n) -
                     0.5 * previous_velocity.middleCols(first, n));
    else
      positions.middleCols(first, n) +=
        time_step * velocity.middleCols(first, n);
    if (second_order)
      {
        // Same size every step: Eigen reuses the storage.
        previous_velocity = velocity;
        has_history       = true;
      }
  }



  void
  NodeAdvection::save(Checkpoint &checkpoint) const
  {
    checkpoint.set_scalar("advection.has_history", has_history ? 1. : 0.);
    checkpoint.set("advection.previous_velocity",
                   previous_velocity.data(),
                   has_history ? previous_velocity.size() : 0);
  }



  void
  NodeAdvection::load(const Checkpoint &checkpoint)
  {
    has_history   = checkpoint.get_scalar("advection.has_history") != 0.;
    const auto &v = checkpoint.get("advection.previous_velocity");
    previous_velocity =
      Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, v.size() / 3);
  }
} // namespace Capsule
