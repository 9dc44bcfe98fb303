// Membrane node advection: forward Euler converges at first order and
// Adams-Bashforth 2 at second order in the time step, for nodes carried by
// a rigid rotation u = omega e_z x X (exact path: a circle).
#include <capsule/membrane/node_advection.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace Capsule;

namespace
{
  /** Error after rotating three nodes through one radian in n steps. */
  double
  rotation_error(const std::string &scheme, const unsigned int n)
  {
    Eigen::Matrix3Xd x(3, 3);
    x << 1., 0., 0.5, 0., 2., -0.5, 0., 0.3, 1.;
    const Eigen::Matrix3Xd x0 = x;
    const double           dt = 1. / n;
    NodeAdvection          advection(scheme);
    Eigen::Matrix3Xd       u(3, 3);
    for (unsigned int s = 0; s < n; ++s)
      {
        for (int j = 0; j < 3; ++j)
          u.col(j) = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(x.col(j)));
        advection.advance(x, u, dt);
      }
    const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(1., Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return (x - rotation * x0).cwiseAbs().maxCoeff();
  }
} // namespace

TEST(NodeAdvection, ConvergenceOrders)
{
  for (const auto &[scheme, order] :
       std::vector<std::pair<std::string, double>>{{"forward Euler", 1.},
                                                   {"Adams-Bashforth 2", 2.}})
    {
      std::vector<double> error;
      for (const unsigned int n : {50u, 100u, 200u, 400u})
        error.push_back(rotation_error(scheme, n));
      for (std::size_t k = 0; k + 1 < error.size(); ++k)
        EXPECT_NEAR(std::log2(error[k] / error[k + 1]), order, 0.1)
          << scheme << " " << error[k] << " " << error[k + 1];
    }
}

TEST(NodeAdvection, UnknownSchemeIsRefused)
{
  EXPECT_THROW(NodeAdvection("Runge-Kutta 4"), InputError);
}
