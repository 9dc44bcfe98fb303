// 'Flow regime = Stokes' on the adaptive mesh (AdaptiveStokesSolver through
// AdaptiveStepper): Couette flow exact to round-off on a banded mesh and
// across re-meshes, planar extension (walls in x and y) too, a Stokes flow with
// a body force and a pressure at the pair's orders (velocity 2, pressure at
// least 1, the weak divergence the stabilization leaves 1) on uniform meshes
// and better than the coarse mesh on a banded one, and two-layer Couette flow
// with a viscosity ratio of 5 converging to the exact piecewise-linear
// profile. Serial and mpirun -np 2.
#include <capsule/fluid/adaptive/adaptive_stepper.h>

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>

#include "test_helpers.h"

using namespace Capsule;

namespace
{
  using Vector = AdaptiveStepper::Vector;

  /** Calls @p f(dof, vertex) for every owned DoF once per cell it is a
   * vertex of. */
  template <typename F>
  void
  for_owned_dofs(const AdaptiveGrid &grid, const F &f)
  {
    for (const auto &cell : grid.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(v, 0);
            if (grid.locally_owned_dofs().is_element(dof))
              f(dof, cell->vertex(v));
          }
  }

  /** Max over owned DoFs of |v - exact(vertex)|, over all ranks. */
  template <typename Exact>
  double
  max_error(const AdaptiveGrid &grid, const Vector &v, const Exact &exact)
  {
    double e = 0;
    for_owned_dofs(grid, [&](const auto dof, const dealii::Point<3> &x) {
      e = std::max(e, std::abs(v[dof] - exact(x)));
    });
    return dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
  }

  /** The L2 norm of v - exact over the box. */
  template <typename Exact>
  double
  l2_error(const AdaptiveGrid &grid, const Vector &v, const Exact &exact)
  {
    Vector ghosted(grid.locally_owned_dofs(),
                   grid.locally_relevant_dofs(),
                   MPI_COMM_WORLD);
    ghosted = v;
    const dealii::ScalarFunctionFromFunctionObject<3> f(exact);
    dealii::Vector<double> cellwise(grid.triangulation().n_active_cells());
    dealii::VectorTools::integrate_difference(grid.dof_handler(),
                                              ghosted,
                                              f,
                                              cellwise,
                                              dealii::QGauss<3>(3),
                                              dealii::VectorTools::L2_norm);
    return dealii::VectorTools::compute_global_error(
      grid.triangulation(), cellwise, dealii::VectorTools::L2_norm);
  }

  FluidParameters
  stokes_parameters(const std::array<double, 3> &extent)
  {
    FluidParameters p;
    p.extent           = extent;
    p.flow_regime      = FlowRegime::stokes;
    p.grid_arrangement = "adaptive";
    p.time_step        = 0.01;
    p.stokes_tolerance = 1e-10;
    return p;
  }
} // namespace

TEST(AdaptiveStokes, CouetteIsExactToRoundOffOnABandedMeshAndAcrossReMeshes)
{
  FluidParameters p = stokes_parameters({{10., 10., 5.}});
  AdaptiveGrid    grid(
    MPI_COMM_WORLD, p.extent, {{4, 4, 2}}, p.periodic(), 2, 2, 2);
  Eigen::Matrix3Xd x =
    CapsuleTest::sphere_points(300, 1.2, Eigen::Vector3d(4.2, 0.5, 2.));
  grid.adapt(x);
  AdaptiveStepper fluid(grid, p);
  // A disturbed start: the solve, not the initial state, gives the flow.
  fluid.set_velocity([](const dealii::Point<3> &y) {
    return std::array<double, 3>{
      {y[1] + 0.1 * std::sin(y[0]), 0.2 * std::cos(y[2]), 0.}};
  });
  const auto   shear    = [](const dealii::Point<3> &y) { return y[1]; };
  const auto   zero     = [](const dealii::Point<3> &) { return 0.; };
  unsigned int remeshes = 0;
  for (unsigned int n = 0; n < 20; ++n)
    {
      fluid.reset_force({{0., 0., 0.}});
      fluid.step();
      EXPECT_LT(max_error(grid, fluid.velocity_field()[0], shear), 1e-9);
      EXPECT_LT(max_error(grid, fluid.velocity_field()[1], zero), 1e-9);
      EXPECT_LT(max_error(grid, fluid.velocity_field()[2], zero), 1e-9);
      EXPECT_LT(max_error(grid, fluid.pressure_field(), zero), 1e-9);
      EXPECT_NEAR(fluid.wall_shear_rate(), 1., 1e-9);
      x.row(0).array() += 0.4;
      remeshes += fluid.refine(x) ? 1 : 0;
    }
  EXPECT_GE(remeshes, 5u);
}

TEST(AdaptiveStokes, WallReactionIsTheShearStressWithHangingNodesOnTheWall)
{
  // The band reaches the top wall, so that hanging nodes lie on it and
  // next to it: the walls' consistent reaction still gives the imposed
  // shear rate of Couette flow to round-off. With a body force f_x = g the
  // top and bottom stresses differ by g H, their mean is still mu gamma_dot
  // (the reaction's force term weighs the wall layer's force alike on both
  // walls), and the solve's balance keeps it to its tolerance.
  FluidParameters p = stokes_parameters({{10., 10., 5.}});
  AdaptiveGrid    grid(
    MPI_COMM_WORLD, p.extent, {{4, 4, 2}}, p.periodic(), 2, 2, 2);
  grid.adapt(
    CapsuleTest::sphere_points(300, 1., Eigen::Vector3d(0.3, 2.2, 0.2)));
  AdaptiveStepper fluid(grid, p);
  // Fine and coarse cells meet on the top wall (boundary id 3).
  std::set<unsigned int> levels;
  for (const auto &cell : grid.dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 3)
          levels.insert(cell->level());
  const unsigned int coarse_and_fine = levels.size() > 1 ? 1 : 0;
  EXPECT_GT(dealii::Utilities::MPI::max(coarse_and_fine, MPI_COMM_WORLD), 0u);
  fluid.reset_force({{0., 0., 0.}});
  fluid.step();
  EXPECT_NEAR(fluid.wall_shear_rate(), 1., 1e-9);
  fluid.reset_force({{0.3, 0., 0.}});
  fluid.step();
  EXPECT_NEAR(fluid.wall_shear_rate(), 1., 1e-8);
}

TEST(AdaptiveStokes, PlanarExtensionWithoutForceIsTheImposedFlow)
{
  // Walls on the x and y faces, which the staggered grid's direct solve
  // cannot take; the right-hand side is only the round-off of -A u_inf.
  FluidParameters p = stokes_parameters({{10., 10., 5.}});
  p.imposed_flow    = ImposedFlow::planar_extension;
  AdaptiveGrid grid(
    MPI_COMM_WORLD, p.extent, {{4, 4, 2}}, p.periodic(), 2, 2, 2);
  grid.adapt(
    CapsuleTest::sphere_points(300, 1.2, Eigen::Vector3d(0.3, 0.2, 0.)));
  AdaptiveStepper fluid(grid, p);
  fluid.reset_force({{0., 0., 0.}});
  fluid.step();
  const auto u    = [](const dealii::Point<3> &x) { return x[0]; };
  const auto v    = [](const dealii::Point<3> &x) { return -x[1]; };
  const auto zero = [](const dealii::Point<3> &) { return 0.; };
  EXPECT_LT(max_error(grid, fluid.velocity_field()[0], u), 1e-9);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[1], v), 1e-9);
  EXPECT_LT(max_error(grid, fluid.velocity_field()[2], zero), 1e-9);
  EXPECT_LT(max_error(grid, fluid.pressure_field(), zero), 1e-9);
}

namespace
{
  /**
   * The Stokes flow of the stream function psi = sin x (1 - y^2)^2 between
   * walls at y = +-1, periodic in x (2 pi) and z, with p = y cos x and
   * mu = 1: u = (sin x g', -cos x g, 0), g = (1 - y^2)^2, driven by the
   * body force f = -Laplace u + grad p. Returns the L2 errors of the
   * velocity and the pressure on @p n cells across y (3n along x, 2 along
   * z), refined @p level times in a band around a ring of points (none for
   * level 0), the largest weak divergence per volume left after the
   * step's projection passes, and the GMRES iterations of the solve.
   */
  struct Errors
  {
    double       velocity, pressure, divergence;
    unsigned int iterations;
  };

  double
  g(const double y)
  {
    return (1 - y * y) * (1 - y * y);
  }

  double
  dg(const double y)
  {
    return -4 * y * (1 - y * y);
  }

  /** The body force of that flow at the DoFs of @p fluid's next step. */
  void
  set_body_force(const AdaptiveGrid &grid, AdaptiveStepper &fluid)
  {
    const auto d2g   = [](double y) { return -4 + 12 * y * y; };
    const auto d3g   = [](double y) { return 24 * y; };
    auto      &force = fluid.reset_force({{0., 0., 0.}});
    for_owned_dofs(grid, [&](const auto dof, const dealii::Point<3> &x) {
      const double s = std::sin(x[0]), c = std::cos(x[0]), y = x[1];
      force[0][dof] = -s * (d3g(y) - dg(y)) - y * s;
      force[1][dof] = c * (d2g(y) - g(y)) + c;
      force[2][dof] = 0.;
    });
    for (auto &f : force)
      f.compress(dealii::VectorOperation::insert);
  }

  /** The parameters of that flow: walls at rest ('channel' without its
   * drive), mu = 1. */
  FluidParameters
  body_force_parameters()
  {
    FluidParameters q = stokes_parameters({{2 * M_PI, 2., 0.5 * M_PI}});
    q.imposed_flow    = ImposedFlow::channel;
    return q;
  }

  Errors
  body_force_errors(const unsigned int n, const unsigned int level)
  {
    const FluidParameters p = body_force_parameters();
    AdaptiveGrid          grid(
      MPI_COMM_WORLD, p.extent, {{3 * n, n, 2}}, p.periodic(), level, 2, 2);
    if (level > 0)
      {
        Eigen::Matrix3Xd ring(3, 200);
        for (unsigned int j = 0; j < 200; ++j)
          ring.col(j) = Eigen::Vector3d(0.6 * std::cos(2 * M_PI * j / 200.),
                                        0.5 * std::sin(2 * M_PI * j / 200.),
                                        0.);
        grid.adapt(ring);
      }
    AdaptiveStepper fluid(grid, p);
    set_body_force(grid, fluid);
    const SolveReport report = fluid.step();
    const auto        u      = [&](const dealii::Point<3> &x) {
      return std::sin(x[0]) * dg(x[1]);
    };
    const auto v = [&](const dealii::Point<3> &x) {
      return -std::cos(x[0]) * g(x[1]);
    };
    const auto w        = [](const dealii::Point<3> &) { return 0.; };
    const auto pressure = [](const dealii::Point<3> &x) {
      return x[1] * std::cos(x[0]);
    };
    const auto &velocity = fluid.velocity_field();
    return {std::sqrt(std::pow(l2_error(grid, velocity[0], u), 2) +
                      std::pow(l2_error(grid, velocity[1], v), 2) +
                      std::pow(l2_error(grid, velocity[2], w), 2)),
            l2_error(grid, fluid.pressure_field(), pressure),
            fluid.max_divergence(),
            report.iterations};
  }
} // namespace

TEST(AdaptiveStokes, BodyForceFlowConvergesAtTheOrdersOfTheStabilizedPair)
{
  const Errors e8 = body_force_errors(8, 0), e16 = body_force_errors(16, 0),
               e32            = body_force_errors(32, 0);
  const double velocity_order = std::log2(e16.velocity / e32.velocity),
               pressure_order = std::log2(e16.pressure / e32.pressure);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "body-force Stokes flow, n = 8, 16, 32: velocity L2 "
              << e8.velocity << ", " << e16.velocity << ", " << e32.velocity
              << " (order " << velocity_order << "); pressure L2 "
              << e8.pressure << ", " << e16.pressure << ", " << e32.pressure
              << " (order " << pressure_order << "); GMRES iterations "
              << e8.iterations << ", " << e16.iterations << ", "
              << e32.iterations << "; max weak divergence " << e8.divergence
              << ", " << e16.divergence << ", " << e32.divergence << std::endl;
  EXPECT_GT(std::log2(e8.velocity / e16.velocity), 1.8);
  EXPECT_GT(velocity_order, 1.8);
  EXPECT_GT(pressure_order, 1.);
  // The stabilization's mass defect, after the projection passes, falls
  // at first order (measured 0.069, 0.035, 0.017).
  EXPECT_GT(std::log2(e16.divergence / e32.divergence), 0.9);
  // The preconditioner is uniform in h: the iterations do not grow from
  // 16 to 32 cells (measured 33, 30 on one rank; 43, 45 on two, whose ML
  // aggregates stop at the partition).
  EXPECT_LE(e32.iterations, 1.2 * e16.iterations + 2);
}

TEST(AdaptiveStokes, BodyForceFlowOnABandedMeshIsBetterThanItsCoarseMesh)
{
  // Hanging nodes in the flow's interior, where the force and the
  // pressure vary: the band (one level finer) must lower the error of the
  // coarse mesh, with no spurious error at its edge.
  const Errors coarse = body_force_errors(8, 0),
               banded = body_force_errors(8, 1),
               fine   = body_force_errors(16, 0);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "body-force Stokes flow, velocity L2: coarse "
              << coarse.velocity << ", banded " << banded.velocity << ", fine "
              << fine.velocity << "; pressure L2 " << coarse.pressure << ", "
              << banded.pressure << ", " << fine.pressure << std::endl;
  EXPECT_LT(banded.velocity, coarse.velocity);
  EXPECT_GT(banded.velocity, fine.velocity);
  EXPECT_LT(banded.pressure, 1.1 * coarse.pressure);
}

namespace
{
  /** Two-layer Couette flow between walls at y = +-1 moving at +-1,
   * viscosity mu1 = 1 below y = 0 and mu2 = 5 above (the DoF field takes
   * the mean at y = 0): max nodal error of u against the exact profile
   * with the shear stress 2 / (1/mu1 + 1/mu2), max |v|, |w| and max |p|. */
  struct TwoLayer
  {
    double u, cross_flow, pressure;
  };

  TwoLayer
  two_layer_errors(const unsigned int n)
  {
    FluidParameters p = stokes_parameters({{2., 2., 1.}});
    AdaptiveGrid    grid(
      MPI_COMM_WORLD, p.extent, {{n, n, n / 2}}, p.periodic(), 0, 2, 2);
    AdaptiveStepper fluid(grid, p);
    const double    mu1 = 1., mu2 = 5.;
    Vector          mu(grid.locally_owned_dofs(), MPI_COMM_WORLD);
    for_owned_dofs(grid, [&](const auto dof, const dealii::Point<3> &x) {
      mu[dof] = std::abs(x[1]) < 1e-12 ? 0.5 * (mu1 + mu2) :
                x[1] < 0               ? mu1 :
                                         mu2;
    });
    mu.compress(dealii::VectorOperation::insert);
    fluid.set_viscosity(mu);
    fluid.reset_force({{0., 0., 0.}});
    fluid.step();
    const double tau   = 2. / (1. / mu1 + 1. / mu2);
    const auto   exact = [&](const dealii::Point<3> &x) {
      return x[1] < 0 ? -1. + tau / mu1 * (x[1] + 1.) :
                          1. - tau / mu2 * (1. - x[1]);
    };
    const auto zero = [](const dealii::Point<3> &) { return 0.; };
    return {max_error(grid, fluid.velocity_field()[0], exact),
            std::max(max_error(grid, fluid.velocity_field()[1], zero),
                     max_error(grid, fluid.velocity_field()[2], zero)),
            max_error(grid, fluid.pressure_field(), zero)};
  }
} // namespace

TEST(AdaptiveStokes, TwoLayerCouetteWithAViscosityRatioConverges)
{
  const auto e8 = two_layer_errors(8), e16 = two_layer_errors(16),
             e32 = two_layer_errors(32);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "two-layer Couette, lambda = 5, n = 8, 16, 32: max error "
              << e8.u << ", " << e16.u << ", " << e32.u << "; max |v|, |w| "
              << e32.cross_flow << ", max |p| " << e32.pressure << std::endl;
  // The Q1 viscosity field is a ramp one cell wide on each side of the
  // interface: an O(h) departure from the sharp profile.
  EXPECT_GT(std::log2(e16.u / e32.u), 0.8);
  EXPECT_LT(e32.u, 0.05);
  // The flow stays plane and the pressure uniform. The pressure rows of
  // the residual scale as h^3 p against h u in the velocity rows, so the
  // GMRES tolerance (1e-10 of the residual) leaves p to about 1e-7 of the
  // shear stress 1.67 (measured 3e-7 on two ranks, 2e-13 on one).
  EXPECT_LT(e32.cross_flow, 1e-8);
  EXPECT_LT(e32.pressure, 1e-5);
}
