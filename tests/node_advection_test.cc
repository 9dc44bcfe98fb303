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
        advection.advance(x, u, dt, {0u, 3u});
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

TEST(NodeAdvection, ARangeMovesItsNodesAsTheWholeDoes)
{
  // One rank's capsules: nodes [1, 3) of four. Two Adams-Bashforth steps
  // so that the history (kept for every node) enters.
  Eigen::Matrix3Xd       x = Eigen::Matrix3Xd::Random(3, 4), whole = x;
  const Eigen::Matrix3Xd u1    = Eigen::Matrix3Xd::Random(3, 4),
                         u2    = Eigen::Matrix3Xd::Random(3, 4);
  const Eigen::Matrix3Xd start = x;
  NodeAdvection          part("Adams-Bashforth 2"), all("Adams-Bashforth 2");
  for (const Eigen::Matrix3Xd *u : {&u1, &u2})
    {
      part.advance(x, *u, 0.1, {1u, 3u});
      all.advance(whole, *u, 0.1, {0u, 4u});
    }
  EXPECT_EQ((x.middleCols(1, 2) - whole.middleCols(1, 2)).norm(), 0.);
  EXPECT_NE((x.middleCols(1, 2) - start.middleCols(1, 2)).norm(), 0.);
  EXPECT_EQ((x.col(0) - start.col(0)).norm(), 0.);
  EXPECT_EQ((x.col(3) - start.col(3)).norm(), 0.);
}
