// FiniteElementViscousStep on meshes with hanging nodes: a box with walls
// at y = 0, 2 pi, periodic in x and z, refined once more inside a ball
// (RefinedBox). Checked: Couette flow is kept to round-off and reached
// from rest; a two-layer Couette flow (viscosity jump) converges to its
// piecewise-linear profile; one step of a manufactured decaying mode,
// which weighs the own-direction derivative twice (1 + delta_cd),
// converges at second order for each component; ML AMG in place of
// Jacobi, at the viscous numbers it is meant for, gives Jacobi's result in
// fewer iterations, and the right result after a change of viscosity.
// Serially and on 2 ranks.
#include <capsule/fluid/finite_element_viscous_step.h>

#include <gtest/gtest.h>

#include "refined_box.h"

#include <cmath>
#include <functional>
#include <memory>
#include <set>

using namespace Capsule;
using namespace dealii;

namespace
{
  using TrilinosVector = TrilinosWrappers::MPI::Vector;

  const std::array<bool, 3> walls_in_y = {{true, false, true}};

  /** The two-layer profile: mu1 below y = pi, mu2 above, u = 0 at y = 0
   * and 1 at y = 2 pi. */
  double
  two_layer(const double y, const double mu1, const double mu2)
  {
    const double tau = 1. / (M_PI / mu1 + M_PI / mu2);
    return y < M_PI ? tau * y / mu1 : 1. - tau * (2 * M_PI - y) / mu2;
  }

  /** Max nodal error of the steady two-layer Couette flow, reached in one
   * step with dt = 1e10 from rest. */
  double
  two_layer_error(const unsigned int refinements)
  {
    const double                  mu1 = 1., mu2 = 4.;
    const CapsuleTest::RefinedBox box(refinements, walls_in_y);
    FiniteElementViscousStep      step(box.dofs,
                                  box.constraints,
                                  {2, 3},
                                  MPI_COMM_WORLD);
    // mu at the nodes: the interface node plane takes the mean.
    step.assemble(1e10,
                  box.interpolate([](const Point<3> &) { return 1.; }),
                  box.interpolate([&](const Point<3> &p) {
                    return std::abs(p[1] - M_PI) < 1e-9 ?
                             0.5 * (mu1 + mu2) :
                             (p[1] < M_PI ? mu1 : mu2);
                  }));
    TrilinosVector u = box.interpolate([](const Point<3> &p) {
      return p[1] > 2 * M_PI - 1e-9 ? 1. : 0.;
    });
    step.apply(0, u, 1e-12);
    return box.max_error(u, [&](const Point<3> &p) {
      return two_layer(p[1], mu1, mu2);
    });
  }

  /** s = sin x sin(y/2) cos z, zero on the walls; component c's operator
   * gives -lambda_c s. One step from (1 + dt mu lambda_c / rho) s must
   * return s. Max nodal error over the three components. */
  double
  decay_error(const unsigned int refinements)
  {
    const double                  dt = 0.1, rho = 2., mu = 0.5;
    const CapsuleTest::RefinedBox box(refinements, walls_in_y);
    FiniteElementViscousStep      step(box.dofs,
                                  box.constraints,
                                  {2, 3},
                                  MPI_COMM_WORLD);
    step.assemble(dt,
                  box.interpolate([&](const Point<3> &) { return rho; }),
                  box.interpolate([&](const Point<3> &) { return mu; }));
    const auto s = [](const Point<3> &p) {
      return std::sin(p[0]) * std::sin(0.5 * p[1]) * std::cos(p[2]);
    };
    const std::array<double, 3> k2 = {{1., 0.25, 1.}};
    double                      e  = 0;
    for (unsigned int c = 0; c < 3; ++c)
      {
        const double lambda = k2[0] + k2[1] + k2[2] + k2[c];
        TrilinosVector       u      = box.interpolate([&](const Point<3> &p) {
          return (1 + dt * mu * lambda / rho) * s(p);
        });
        EXPECT_GT(step.apply(c, u, 1e-12), 0u);
        e = std::max(e, box.max_error(u, s));
      }
    return e;
  }
} // namespace

TEST(FiniteElementViscousStep, CouetteIsKeptAndReachedWithHangingNodes)
{
  const CapsuleTest::RefinedBox box(2, walls_in_y);
  ASSERT_GT(box.n_hanging(), 0u);
  FiniteElementViscousStep step(box.dofs, box.constraints, {2, 3}, MPI_COMM_WORLD);
  const auto couette = [](const Point<3> &p) { return p[1] / (2 * M_PI); };
  const auto one     = [](const Point<3> &) { return 1.; };

  step.assemble(0.1, box.interpolate(one), box.interpolate(one));
  TrilinosVector u = box.interpolate(couette);
  for (unsigned int n = 0; n < 20; ++n)
    step.apply(0, u, 1e-12);
  EXPECT_LT(box.max_error(u, couette), 1e-12);

  step.assemble(1e10, box.interpolate(one), box.interpolate(one));
  u = box.interpolate([](const Point<3> &p) {
    return p[1] > 2 * M_PI - 1e-9 ? 1. : 0.;
  });
  // One backward-Euler step leaves the slowest mode (rate mu/rho * 1/4)
  // times 1 / (1 + dt / 4), 4e-10.
  step.apply(0, u, 1e-13);
  EXPECT_LT(box.max_error(u, couette), 1e-8);
}

TEST(FiniteElementViscousStep, TwoLayerCouetteConvergesWithHangingNodes)
{
  const double e1 = two_layer_error(3), e2 = two_layer_error(4);
  const double order = std::log2(e1 / e2);
  std::cout << "two-layer max error " << e1 << ", " << e2 << ": order "
            << order << std::endl;
  // First order: mu is nodal, so the cells next to the jump see it
  // smeared over one cell.
  EXPECT_GT(order, 0.85);
}

TEST(FiniteElementViscousStep, DecayingModeConvergesAtSecondOrder)
{
  const double e1 = decay_error(3), e2 = decay_error(4);
  const double order = std::log2(e1 / e2);
  std::cout << "decay max error " << e1 << ", " << e2 << ": order " << order
            << std::endl;
  EXPECT_GT(order, 1.8);
}

TEST(FiniteElementViscousStep, MultigridGivesJacobisResultInFewerIterations)
{
  // nu dt / h^2 = 32 at the finest spacing (2 pi / 32).
  const double                  dt = 5., rho = 2., mu = 0.5;
  const CapsuleTest::RefinedBox box(3, walls_in_y);
  const auto                    s = [](const Point<3> &p) {
    return std::sin(p[0]) * std::sin(0.5 * p[1]) * std::cos(p[2]);
  };
  std::array<std::unique_ptr<FiniteElementViscousStep>, 2> steps;
  for (unsigned int m = 0; m < 2; ++m)
    {
      steps[m] = std::make_unique<FiniteElementViscousStep>(
        box.dofs,
        box.constraints,
        std::set<types::boundary_id>{2, 3},
        MPI_COMM_WORLD,
        m == 1);
      steps[m]->assemble(dt,
                         box.interpolate([&](const Point<3> &) { return rho; }),
                         box.interpolate([&](const Point<3> &) { return mu; }));
    }
  // Then a viscosity twice as large in the ball: with the first matrices'
  // AMG CG stalled (its Chebyshev bounds are the old matrix's), so the
  // step falls back to Jacobi until the next assemble().
  const TrilinosVector ball = box.interpolate([&](const Point<3> &p) {
    return p.distance(Point<3>(M_PI, M_PI, M_PI)) < M_PI / 2 ? 2 * mu : mu;
  });
  for (unsigned int update = 0; update < 2; ++update)
    {
      if (update == 1)
        for (auto &step : steps)
          step->update_viscosity(ball);
      for (unsigned int c = 0; c < 3; ++c)
        {
          std::array<TrilinosVector, 2> u;
          std::array<unsigned int, 2>   iterations;
          for (unsigned int m = 0; m < 2; ++m)
            {
              u[m] = box.interpolate(s);
              TrilinosVector zero(u[m]);
              zero = 0.;
              steps[m]->set_warm_start(c, zero);
              iterations[m] = steps[m]->apply(c, u[m], 1e-12);
            }
          const double scale = u[0].linfty_norm();
          u[1].add(-1., u[0]);
          EXPECT_LT(u[1].linfty_norm(), 1e-9 * scale)
            << "component " << c << ", update " << update;
          if (update == 0)
            {
              EXPECT_LT(2 * iterations[1], iterations[0])
                << "component " << c << ": AMG " << iterations[1]
                << ", Jacobi " << iterations[0];
            }
        }
    }
}
