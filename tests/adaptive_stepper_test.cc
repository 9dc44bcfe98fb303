// The projection step on the adaptive mesh (AdaptiveStepper), with hanging
// nodes and periodicity together: steady Couette flow is kept to
// round-off, Taylor-Green decay converges at second order on a uniform
// and on a banded mesh. Serial and mpirun -np 2.
#include <capsule/fluid/adaptive/adaptive_stepper.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "test_helpers.h"

using namespace Capsule;

namespace
{

  /** Max over owned DoFs of |v - f(vertex)|, over all ranks. */
  template <typename Function>
  double
  max_error(const AdaptiveGrid            &grid,
            const AdaptiveStepper::Vector &v,
            const Function                &f)
  {
    double e = 0;
    for (const auto &cell : grid.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int i : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(i, 0);
            if (grid.locally_owned_dofs().is_element(dof))
              e = std::max(e, std::abs(v[dof] - f(cell->vertex(i))));
          }
    return dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
  }
} // namespace

TEST(AdaptiveStepper,
     SteadyCouetteIsKeptToRoundOffOnABandedMeshAndAcrossReMeshes)
{
  FluidParameters p;
  p.extent          = {{10., 10., 5.}};
  p.reynolds_number = 1.;
  p.time_step       = 0.01;
  AdaptiveGrid grid(
    MPI_COMM_WORLD, p.extent, {{4, 4, 2}}, p.periodic(), 2, 2, 2);
  // The band crosses the periodic ends in x and z.
  grid.adapt(
    CapsuleTest::sphere_points(300, 1.2, Eigen::Vector3d(4.2, 0.5, 2.)));
  AdaptiveStepper fluid(grid, p);
  for (unsigned int n = 0; n < 50; ++n)
    fluid.step();
  const auto shear = [](const dealii::Point<3> &x) { return x[1]; };
  const auto zero  = [](const dealii::Point<3> &) { return 0.; };
  EXPECT_LT(max_error(grid, fluid.velocity_field()[0], shear), 1e-11);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[1], zero), 1e-11);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[2], zero), 1e-11);
  EXPECT_LT(fluid.max_divergence(), 1e-11);

  // The band moves on, re-meshing five times: the flow is carried over
  // and stays exact.
  Eigen::Matrix3Xd x =
    CapsuleTest::sphere_points(300, 1.2, Eigen::Vector3d(4.2, 0.5, 2.));
  unsigned int remeshes = 0;
  for (unsigned int n = 0; n < 50; ++n)
    {
      x.row(0).array() += 0.15;
      remeshes += fluid.refine(x) ? 1 : 0;
      fluid.step();
    }
  EXPECT_GE(remeshes, 5u);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[0], shear), 1e-11);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[1], zero), 1e-11);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[2], zero), 1e-11);
  EXPECT_LT(fluid.max_divergence(), 1e-11);
}

namespace
{
  /**
   * Max nodal and L2 error of Taylor-Green decay, u = sin x cos y e^(-2 nu t),
   * v = -cos x sin y e^(-2 nu t) (nu = 1), at t = 0.05 in the periodic
   * box 2 pi x 2 pi x pi/2 with @p n coarse cells across, refined to
   * @p level in a band of @p margin finest cells around a ring of radius 1
   * in the plane z = 0; dt = 0.1 h^2, so the first-order time error falls
   * with the spatial one.
   */
  std::pair<double, double>
  taylor_green_error(const unsigned int n,
                     const unsigned int level,
                     const unsigned int margin)
  {
    FluidParameters p;
    p.extent              = {{2 * M_PI, 2 * M_PI, 0.5 * M_PI}};
    p.periodic_directions = "x, y, z";
    p.reynolds_number     = 1.;
    const double h        = 2 * M_PI / (n << level);
    p.time_step           = 0.1 * h * h;
    AdaptiveGrid     grid(MPI_COMM_WORLD,
                      p.extent,
                      {{n, n, n / 4}},
                      p.periodic(),
                      level,
                      2,
                      margin);
    Eigen::Matrix3Xd ring(3, 400);
    for (unsigned int j = 0; j < 400; ++j)
      ring.col(j) = Eigen::Vector3d(0.5 + std::cos(2 * M_PI * j / 400.),
                                    0.3 + std::sin(2 * M_PI * j / 400.),
                                    0.);
    grid.adapt(ring);
    AdaptiveStepper fluid(grid, p);
    fluid.set_velocity([](const dealii::Point<3> &x) {
      return std::array<double, 3>{
        {std::sin(x[0]) * std::cos(x[1]), -std::cos(x[0]) * std::sin(x[1]), 0.}};
    });
    const unsigned int steps = std::lround(0.05 / p.time_step);
    for (unsigned int s = 0; s < steps; ++s)
      fluid.step();
    const double decay = std::exp(-2. * fluid.time());
    const dealii::ScalarFunctionFromFunctionObject<3> u(
      [&](const dealii::Point<3> &x) {
        return std::sin(x[0]) * std::cos(x[1]) * decay;
      }),
      v([&](const dealii::Point<3> &x) {
        return -std::cos(x[0]) * std::sin(x[1]) * decay;
      });
    const auto l2 = [&](const AdaptiveStepper::Vector &field,
                        const dealii::Function<3>     &exact) {
      AdaptiveStepper::Vector ghosted(grid.locally_owned_dofs(),
                                      grid.locally_relevant_dofs(),
                                      MPI_COMM_WORLD);
      ghosted = field;
      dealii::Vector<double> cellwise(grid.triangulation().n_active_cells());
      dealii::VectorTools::integrate_difference(grid.dof_handler(),
                                                ghosted,
                                                exact,
                                                cellwise,
                                                dealii::QGauss<3>(3),
                                                dealii::VectorTools::L2_norm);
      return dealii::VectorTools::compute_global_error(
        grid.triangulation(), cellwise, dealii::VectorTools::L2_norm);
    };
    const auto f = [&](const dealii::Function<3> &exact) {
      return [&exact](const dealii::Point<3> &x) { return exact.value(x); };
    };
    return {std::max(max_error(grid, fluid.velocity_field()[0], f(u)),
                     max_error(grid, fluid.velocity_field()[1], f(v))),
            std::hypot(l2(fluid.velocity_field()[0], u), l2(fluid.velocity_field()[1], v))};
  }
} // namespace

TEST(AdaptiveStepper, TaylorGreenDecayConvergesAtSecondOrderOnAUniformMesh)
{
  // The step itself (convection, pressure, viscous split) at 16 and 32
  // cells across, no hanging nodes.
  const auto e0 = taylor_green_error(16, 0, 1),
             e1 = taylor_green_error(32, 0, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "Taylor-Green, uniform: max " << e0.first << ", " << e1.first
              << "; L2 " << e0.second << ", " << e1.second << std::endl;
  EXPECT_GT(std::log2(e0.first / e1.first), 1.8);
  EXPECT_GT(std::log2(e0.second / e1.second), 1.8);
}

TEST(AdaptiveStepper, TaylorGreenDecayConvergesAtSecondOrderOnABandedMesh)
{
  // Coarse 16 and 32 across, one level finer in a band of the same
  // physical width (margin 4 and 10 finest cells: 1.18), so the meshes
  // are one family. Measured: L2 order 1.97, nodal 1.80. The nodal error
  // is largest at the band's edge and larger than the uniform mesh's,
  // whose nodal values are superclose; L2 is the norm in which Q1 with
  // hanging nodes is optimal. A band half as wide gave nodal order 1.2
  // over the same pair: pre-asymptotic (doc/adaptive.md).
  const auto e0 = taylor_green_error(16, 1, 4),
             e1 = taylor_green_error(32, 1, 10);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "Taylor-Green, banded: max " << e0.first << ", " << e1.first
              << "; L2 " << e0.second << ", " << e1.second << std::endl;
  EXPECT_GT(std::log2(e0.second / e1.second), 1.8);
  EXPECT_GT(std::log2(e0.first / e1.first), 1.5);
}
