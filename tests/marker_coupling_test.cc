// Kernels and the spreading/interpolation pair: partition of unity,
// adjointness, force conservation, exact uniform interpolation, markers
// near periodic faces, and the wall check.
#include <capsule/coupling/kernel.h>
#include <capsule/coupling/marker_coupling.h>

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace Capsule;

namespace
{
  const std::vector<std::string> kernels = {"cosine",
                                            "peskin 4-point",
                                            "linear",
                                            "cubic B-spline",
                                            "divergence-conforming B-spline"};

  /** Random positions in the box, some within a kernel width of the
   * periodic x and z faces, all clear of the y walls. */
  Eigen::Matrix3Xd
  markers(const unsigned int n, std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> u(-1., 1.);
    Eigen::Matrix3Xd                       x(3, n);
    for (unsigned int j = 0; j < n; ++j)
      {
        x(0, j) = (j % 3 == 0) ? 1.97 + 0.03 * u(rng) : 2. * u(rng);
        x(1, j) = 0.45 * u(rng);
        x(2, j) = (j % 4 == 0) ? -0.99 + 0.02 * u(rng) : u(rng);
      }
    return x;
  }
} // namespace

TEST(Kernel, PartitionOfUnity)
{
  std::mt19937                           rng(5);
  std::uniform_real_distribution<double> u(-3., 3.);
  for (const auto &name : kernels)
    {
      const auto kernel = Kernel::create(name);
      for (unsigned int n = 0; n < 100; ++n)
        {
          const double r   = u(rng);
          double       sum = 0;
          for (int i = -10; i <= 10; ++i)
            sum += kernel->weight(r - i);
          EXPECT_NEAR(sum, 1., 1e-14) << name << " at r = " << r;
        }
      EXPECT_EQ(kernel->weight(kernel->support()), 0.);
    }
}

TEST(Kernel, DivergenceConformingPairDifferentiatesIntoItsCompanion)
{
  // phi'(r) = psi(r + 1/2) - psi(r - 1/2), psi a partition of unity too:
  // what makes the staggered interpolation divergence-free.
  const auto    kernel = Kernel::create("divergence-conforming B-spline");
  const Kernel &psi    = kernel->transverse();
  ASSERT_NE(&psi, kernel.get());
  std::mt19937                           rng(11);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  const double                           delta = 1e-5;
  for (unsigned int n = 0; n < 200; ++n)
    {
      const double r = u(rng);
      const double derivative =
        (kernel->weight(r + delta) - kernel->weight(r - delta)) / (2 * delta);
      EXPECT_NEAR(derivative, psi.weight(r + 0.5) - psi.weight(r - 0.5), 1e-9)
        << "r = " << r;
      double sum = 0;
      for (int i = -10; i <= 10; ++i)
        sum += psi.weight(r - i);
      EXPECT_NEAR(sum, 1., 1e-14) << "r = " << r;
    }
  EXPECT_EQ(psi.weight(1.5), 0.);
  const auto cubic = Kernel::create("cubic B-spline");
  EXPECT_EQ(&cubic->transverse(), cubic.get());
}

TEST(MarkerCoupling, ConservationAdjointnessAndUniformFlow)
{
  // Box [-2, 2] x [-1, 1] x [-1, 1], periodic x and z, walls in y.
  const LatticeLayout         layout({{16, 8, 8}},
                             {{true, false, true}},
                             {{0.25, 0.25, 0.25}});
  const std::array<double, 3> lower = {{-2., -1., -1.}};
  const double                cell  = 0.25 * 0.25 * 0.25;
  std::mt19937                rng(9);
  for (const auto &name : kernels)
    {
      const auto       kernel = Kernel::create(name);
      MarkerCoupling   coupling(layout, lower, *kernel);
      Eigen::Matrix3Xd x = markers(50, rng);
      coupling.update(x);

      Eigen::Matrix3Xd                   F = Eigen::Matrix3Xd::Random(3, 50);
      std::array<std::vector<double>, 3> f;
      for (auto &c : f)
        c.assign(layout.size(), 0.);
      coupling.spread(F, f);
      // Total force: sum_q f_q Delta V = sum_j F_j.
      for (unsigned int d = 0; d < 3; ++d)
        {
          double total = 0;
          for (const double v : f[d])
            total += v * cell;
          EXPECT_NEAR(total, F.row(d).sum(), 1e-12) << name;
        }

      // Adjointness with a random grid field.
      std::array<std::vector<double>, 3>     u;
      std::uniform_real_distribution<double> r(-1., 1.);
      for (auto &c : u)
        {
          c.resize(layout.size());
          for (auto &v : c)
            v = r(rng);
        }
      Eigen::Matrix3Xd U;
      coupling.interpolate(u, U);
      double grid = 0;
      for (unsigned int d = 0; d < 3; ++d)
        for (std::size_t q = 0; q < layout.size(); ++q)
          grid += f[d][q] * u[d][q] * cell;
      EXPECT_NEAR(grid, (F.array() * U.array()).sum(), 1e-12) << name;

      // A uniform velocity is interpolated exactly.
      for (unsigned int d = 0; d < 3; ++d)
        u[d].assign(layout.size(), 0.5 + d);
      coupling.interpolate(u, U);
      for (unsigned int j = 0; j < 50; ++j)
        for (unsigned int d = 0; d < 3; ++d)
          EXPECT_NEAR(U(d, j), 0.5 + d, 1e-14) << name;
    }
}

TEST(MarkerCoupling, SpreadingOntoLayersIsTheWholeSpreadingThere)
{
  // Two ranks' z layers [0, 3) and [3, 8) of the box above, with stencils
  // wrapping through the periodic z boundary: on its layers each part is
  // the whole spreading to the bit (the same sums in the same order), and
  // nothing elsewhere; a node range interpolates those nodes alone.
  const LatticeLayout         layout({{16, 8, 8}},
                             {{true, false, true}},
                             {{0.25, 0.25, 0.25}});
  const std::array<double, 3> lower = {{-2., -1., -1.}};
  std::mt19937                rng(4);
  const auto                  kernel = Kernel::create("cosine");
  MarkerCoupling              coupling(layout, lower, *kernel);
  const Eigen::Matrix3Xd      x = markers(40, rng);
  coupling.update(x);
  const Eigen::Matrix3Xd             F = Eigen::Matrix3Xd::Random(3, 40);
  std::array<std::vector<double>, 3> whole;
  for (auto &c : whole)
    c.assign(layout.size(), 0.);
  coupling.spread(F, whole);
  for (const std::pair<unsigned int, unsigned int> layers :
       {std::make_pair(0u, 3u), std::make_pair(3u, 8u)})
    {
      std::array<std::vector<double>, 3> part;
      for (auto &c : part)
        c.assign(layout.size(), 0.);
      coupling.spread(F, part, layers);
      for (unsigned int d = 0; d < 3; ++d)
        for (unsigned int k = 0; k < 8; ++k)
          for (unsigned int j = 0; j < 8; ++j)
            for (unsigned int i = 0; i < 16; ++i)
              {
                const std::size_t q = layout.index(i, j, k);
                const bool inside   = k >= layers.first && k < layers.second;
                ASSERT_EQ(part[d][q], inside ? whole[d][q] : 0.)
                  << "point " << i << ", " << j << ", " << k;
              }
    }
  std::array<std::vector<double>, 3> u;
  for (unsigned int d = 0; d < 3; ++d)
    u[d].assign(layout.size(), 1. + d);
  Eigen::Matrix3Xd U = Eigen::Matrix3Xd::Zero(3, 40);
  coupling.interpolate(u, U, {10u, 25u});
  EXPECT_EQ(U.leftCols(10).norm() + U.rightCols(15).norm(), 0.);
  EXPECT_NEAR((U.middleCols(10, 15).colwise() - Eigen::Vector3d(1., 2., 3.))
                .cwiseAbs()
                .maxCoeff(),
              0.,
              1e-14);
}

TEST(MarkerCoupling, StencilReachingAWallIsRefused)
{
  const LatticeLayout layout({{16, 8, 8}},
                             {{true, false, true}},
                             {{0.25, 0.25, 0.25}});
  const auto          kernel = Kernel::create("cosine");
  MarkerCoupling      coupling(layout, {{-2., -1., -1.}}, *kernel);
  Eigen::Matrix3Xd    x(3, 2);
  x << 0., 0.1, 0., 0.7, 0., 0.;
  coupling.update(x.leftCols(1)); // y = 0: fine
  try
    {
      coupling.update(x); // y = 0.7: the stencil reaches y = 1
      ADD_FAILURE() << "accepted";
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_NE(std::string(e.what()).find("node 1"), std::string::npos)
        << e.what();
      EXPECT_NE(std::string(e.what()).find("wall"), std::string::npos);
    }
}
