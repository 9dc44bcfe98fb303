// The coupling per velocity component on the staggered grid: each
// component spreads onto and interpolates from its own faces with the
// properties of the vertex coupling (partition of unity, total force,
// adjointness, periodic wrap, wall refusal), for every kernel.
#include <capsule/coupling/kernel.h>
#include <capsule/fluid/lattice/velocity_coupling.h>
#include <capsule/fluid/staggered/staggered_stepper.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace Capsule;

namespace
{
  FluidParameters
  box()
  {
    FluidParameters p;
    p.extent           = {{4., 4., 2.}};
    p.n_cells          = {{16, 16, 8}};
    p.grid_arrangement = "staggered";
    p.pressure_solver  = "finite difference FFT";
    return p;
  }

  /** Nodes scattered in the box off the walls, some across the periodic x
   * and z faces. */
  Eigen::Matrix3Xd
  nodes(const unsigned int n)
  {
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> x(-2., 2.), y(-1.2, 1.2), z(-1., 1.);
    Eigen::Matrix3Xd                       positions(3, n);
    for (unsigned int j = 0; j < n; ++j)
      positions.col(j) = Eigen::Vector3d(x(random), y(random), z(random));
    return positions;
  }
} // namespace

TEST(VelocityCoupling, EachComponentOnItsFacesIsConsistentAndAdjoint)
{
  StaggeredStepper fluid(MPI_COMM_SELF, box());
  const double     volume = std::pow(0.25, 3);
  for (const std::string name : {"cosine",
                                 "peskin 4-point",
                                 "linear",
                                 "cubic B-spline",
                                 "divergence-conforming B-spline"})
    {
      const auto       kernel = Kernel::create(name);
      VelocityCoupling coupling(fluid, *kernel);
      const auto       x = nodes(40);
      coupling.update(x);

      // A uniform field is interpolated exactly (partition of unity).
      std::array<std::vector<double>, 3> u;
      for (unsigned int c = 0; c < 3; ++c)
        u[c].assign(fluid.velocity_layout(c).size(), 1. + c);
      Eigen::Matrix3Xd velocities;
      coupling.interpolate(u, velocities);
      for (unsigned int c = 0; c < 3; ++c)
        EXPECT_NEAR((velocities.row(c).array() - (1. + c)).abs().maxCoeff(),
                    0.,
                    1e-13)
          << name << ", component " << c;

      // The spread force integrates to the nodal total, per component.
      std::mt19937                           random(3);
      std::uniform_real_distribution<double> value(-1., 1.);
      Eigen::Matrix3Xd                       forces(3, x.cols());
      for (Eigen::Index j = 0; j < forces.size(); ++j)
        forces.data()[j] = value(random);
      std::array<std::vector<double>, 3> density;
      for (unsigned int c = 0; c < 3; ++c)
        density[c].assign(fluid.velocity_layout(c).size(), 0.);
      coupling.spread(forces, density);
      for (unsigned int c = 0; c < 3; ++c)
        {
          double total = 0;
          for (const double f : density[c])
            total += f * volume;
          EXPECT_NEAR(total, forces.row(c).sum(), 1e-12)
            << name << ", component " << c;
        }

      // Adjointness: sum_q f . u dV = sum_j F_j . U_j for any field.
      for (unsigned int c = 0; c < 3; ++c)
        for (double &v : u[c])
          v = value(random);
      coupling.interpolate(u, velocities);
      double grid_side = 0;
      for (unsigned int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < u[c].size(); ++q)
          grid_side += density[c][q] * u[c][q] * volume;
      EXPECT_NEAR(grid_side, (forces.array() * velocities.array()).sum(), 1e-12)
        << name;
    }
}

TEST(VelocityCoupling, ComponentsUseTheirOwnPoints)
{
  // A linear field sampled on each component's faces is interpolated
  // exactly by the first-moment-free kernels at any node: the faces'
  // positions must be the ones the stepper uses.
  StaggeredStepper                   fluid(MPI_COMM_SELF, box());
  const auto                         kernel = Kernel::create("peskin 4-point");
  VelocityCoupling                   coupling(fluid, *kernel);
  std::array<std::vector<double>, 3> u;
  for (unsigned int c = 0; c < 3; ++c)
    {
      const auto &l = fluid.velocity_layout(c);
      u[c].resize(l.size());
      for (unsigned int k = 0; k < l.n_points(2); ++k)
        for (unsigned int j = 0; j < l.n_points(1); ++j)
          for (unsigned int i = 0; i < l.n_points(0); ++i)
            u[c][l.index(i, j, k)] = fluid.position(c, {{i, j, k}})[1];
    }
  Eigen::Matrix3Xd x(3, 2);
  x.col(0) = Eigen::Vector3d(0.3, 0.41, -0.2);
  x.col(1) = Eigen::Vector3d(-0.77, -0.9, 0.35);
  coupling.update(x);
  Eigen::Matrix3Xd velocities;
  coupling.interpolate(u, velocities);
  for (unsigned int c = 0; c < 3; ++c)
    for (unsigned int j = 0; j < 2; ++j)
      EXPECT_NEAR(velocities(c, j), x(1, j), 1e-12) << c << ", " << j;
}

TEST(VelocityCoupling, DivergenceConformingKernelKeepsTheFieldDivergenceFree)
{
  // u = curl_h A, central differences of an analytic potential at the
  // faces: its discrete divergence vanishes to round-off. The continuous
  // divergence of the interpolated field, by central differences at the
  // nodes, vanishes with the divergence-conforming pair and not with the
  // cubic B-spline on every component (the same kernel along each
  // component's own direction, so only the transverse kernel differs).
  StaggeredStepper            fluid(MPI_COMM_SELF, box());
  const std::array<double, 3> h         = {{fluid.grid().spacing(0),
                                            fluid.grid().spacing(1),
                                            fluid.grid().spacing(2)}};
  const auto                  potential = [](const unsigned int           b,
                            const std::array<double, 3> &x) {
    const double k = 2. * M_PI;
    return std::sin(k * x[0] + b) * std::cos(k * x[2] - 0.5 * b) *
             std::sin(1.7 * x[1] + 0.3 * b) +
           0.3 * std::cos(0.5 * k * x[0] * (1 + b % 2) + k * x[2]);
  };
  std::array<std::vector<double>, 3> u;
  for (unsigned int c = 0; c < 3; ++c)
    {
      const auto        &l = fluid.velocity_layout(c);
      const unsigned int a = (c + 1) % 3, b = (c + 2) % 3;
      u[c].resize(l.size());
      for (unsigned int k = 0; k < l.n_points(2); ++k)
        for (unsigned int j = 0; j < l.n_points(1); ++j)
          for (unsigned int i = 0; i < l.n_points(0); ++i)
            {
              const auto x = fluid.position(c, {{i, j, k}});
              // (curl A)_c = d_a A_b - d_b A_a.
              const auto shifted = [&x](const unsigned int d, const double s) {
                auto y = x;
                y[d] += s;
                return y;
              };
              u[c][l.index(i, j, k)] = (potential(b, shifted(a, 0.5 * h[a])) -
                                        potential(b, shifted(a, -0.5 * h[a]))) /
                                         h[a] -
                                       (potential(a, shifted(b, 0.5 * h[b])) -
                                        potential(a, shifted(b, -0.5 * h[b]))) /
                                         h[b];
            }
    }

  std::mt19937                           random(5);
  std::uniform_real_distribution<double> x(-2., 2.), y(-1., 1.), z(-1., 1.);
  const double                           delta = 1e-5;
  Eigen::Matrix3Xd                       positions(3, 7 * 20);
  for (unsigned int j = 0; j < 20; ++j)
    {
      const Eigen::Vector3d p(x(random), y(random), z(random));
      positions.col(7 * j) = p;
      for (unsigned int d = 0; d < 3; ++d)
        for (unsigned int s = 0; s < 2; ++s)
          positions.col(7 * j + 1 + 2 * d + s) =
            p + (s == 0 ? delta : -delta) * Eigen::Vector3d::Unit(d);
    }
  for (const std::string name :
       {"divergence-conforming B-spline", "cubic B-spline"})
    {
      const auto       kernel = Kernel::create(name);
      VelocityCoupling coupling(fluid, *kernel);
      coupling.update(positions);
      Eigen::Matrix3Xd velocities;
      coupling.interpolate(u, velocities);
      double max_divergence = 0, max_derivative = 0;
      for (unsigned int j = 0; j < 20; ++j)
        {
          double divergence = 0;
          for (unsigned int d = 0; d < 3; ++d)
            {
              const double derivative = (velocities(d, 7 * j + 1 + 2 * d) -
                                         velocities(d, 7 * j + 2 + 2 * d)) /
                                        (2 * delta);
              divergence += derivative;
              max_derivative = std::max(max_derivative, std::abs(derivative));
            }
          max_divergence = std::max(max_divergence, std::abs(divergence));
        }
      ASSERT_GT(max_derivative, 1.) << name;
      if (name == "cubic B-spline")
        EXPECT_GT(max_divergence, 1e-2 * max_derivative) << name;
      else
        EXPECT_LT(max_divergence, 1e-8 * max_derivative) << name;
    }
}

TEST(VelocityCoupling, StencilReachingAWallIsRefused)
{
  StaggeredStepper fluid(MPI_COMM_SELF, box());
  const auto       kernel = Kernel::create("cosine");
  VelocityCoupling coupling(fluid, *kernel);
  Eigen::Matrix3Xd x(3, 1);
  x.col(0) = Eigen::Vector3d(0., 1.8, 0.);
  EXPECT_THROW(coupling.update(x), std::runtime_error);
}
