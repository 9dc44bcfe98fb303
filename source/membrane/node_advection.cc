#include <capsule/membrane/node_advection.h>

#include <stdexcept>

namespace Capsule
{
  NodeAdvection::NodeAdvection(const std::string &scheme)
    : second_order(scheme == "Adams-Bashforth 2")
  {
    if (!second_order && scheme != "forward Euler")
      throw std::invalid_argument("unknown node advection scheme '" + scheme +
                                  "'");
  }



  void
  NodeAdvection::advance(Eigen::Matrix3Xd       &positions,
                         const Eigen::Matrix3Xd &velocity,
                         const double            time_step)
  {
    if (second_order && has_history)
      positions += time_step * (1.5 * velocity - 0.5 * previous_velocity);
    else
      positions += time_step * velocity;
    if (second_order)
      {
        // Same size every step: Eigen reuses the storage.
        previous_velocity = velocity;
        has_history       = true;
      }
  }
} // namespace Capsule
