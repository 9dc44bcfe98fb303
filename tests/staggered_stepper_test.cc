// The staggered (marker-and-cell) projection step: exact and analytic
// flows at their orders, the divergence after the projection at
// round-off, variable viscosity, refused time steps.
#include <capsule/base/input_error.h>
#include <capsule/fluid/staggered/staggered_stepper.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "staggered_helpers.h"

using namespace Capsule;
using CapsuleTest::max_error;
using CapsuleTest::sample;

namespace
{
  FluidParameters
  staggered(FluidParameters p)
  {
    p.grid_arrangement = "staggered";
    p.pressure_solver  = "finite difference FFT";
    return p;
  }

  FluidParameters
  shear_box(const unsigned int n)
  {
    FluidParameters p;
    p.extent          = {{2., 2., 1.}};
    p.n_cells         = {{n, n, n / 2}};
    p.imposed_flow    = "simple shear";
    p.reynolds_number = 1.;
    p.time_step       = 1e-3;
    return staggered(p);
  }
} // namespace

TEST(StaggeredStepper, SteadyLinearFlowsAreKeptToRoundOff)
{
  // Shear between walls in y (and in y and z), and planar extension with
  // its Dirichlet faces: linear fields the discrete operators reproduce
  // exactly. The extension's convection (exact for a linear field on the
  // faces) is balanced by the pressure -rho (x^2 + y^2) / 2, whose face
  // gradient is exact too; it starts from it (from p = 0 the first step's
  // viscous sweep of the pressure increment leaves a transient near the
  // Dirichlet faces, 1.5e-9 after 200 steps, that decays with the flow's
  // slowest viscous mode).
  struct Case
  {
    std::string flow, periodic;
  };
  for (const auto &c : std::vector<Case>{{"simple shear", "auto"},
                                         {"simple shear", "x"},
                                         {"planar extension", "auto"}})
    {
      FluidParameters p     = shear_box(16);
      p.imposed_flow        = c.flow;
      p.periodic_directions = c.periodic;
      p.extent              = {{2., 2., 1.}};
      StaggeredStepper fluid(MPI_COMM_WORLD, p);
      const auto       exact = [&](const std::array<double, 3> &x) {
        return p.imposed_velocity(x);
      };
      if (c.flow == "planar extension")
        fluid.set_pressure([&](const std::array<double, 3> &x) {
          return -0.5 * p.density() * (x[0] * x[0] + x[1] * x[1]);
        });
      for (unsigned int n = 0; n < 200; ++n)
        {
          fluid.step();
          ASSERT_LT(fluid.max_divergence(), 1e-11) << c.flow << ", " << n;
        }
      EXPECT_LT(max_error(fluid, exact), 1e-12)
        << c.flow << ", periodic " << c.periodic;
    }
}

TEST(StaggeredStepper, StartUpCouetteConvergesAtSecondOrderInSpace)
{
  // Walls at y = -+1 set in motion with -+1 at t = 0 from rest:
  // u = y - sum_n 2 (-1)^(n+1)/(n pi) sin(n pi y) exp(-nu n^2 pi^2 t).
  std::vector<double> errors;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      FluidParameters p = shear_box(n);
      p.n_cells         = {{8, n, 8}};
      p.time_step       = 1e-4;
      StaggeredStepper fluid(MPI_COMM_WORLD, p);
      fluid.set_velocity([](const std::array<double, 3> &) {
        return std::array<double, 3>{{0., 0., 0.}};
      });
      while (fluid.time() < 0.05 - 1e-12)
        fluid.step();
      const double nu = p.viscosity / p.density();
      errors.push_back(max_error(fluid, [&](const std::array<double, 3> &x) {
        double u = x[1];
        for (unsigned int m = 1; m < 200; ++m)
          u -= 2. * (m % 2 ? 1. : -1.) / (m * M_PI) *
               std::sin(m * M_PI * x[1]) *
               std::exp(-nu * m * m * M_PI * M_PI * fluid.time());
        return std::array<double, 3>{{u, 0., 0.}};
      }));
      std::cout << "start-up Couette, n = " << n << ": max error "
                << errors.back() << std::endl;
    }
  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 1.8)
      << errors[k] << " -> " << errors[k + 1];
}

TEST(StaggeredStepper, TaylorGreenDecaysAtSecondOrderDivergenceFree)
{
  // u = sin x cos y, v = -cos x sin y in a periodic box of side 2 pi, an
  // exact solution decaying as exp(-2 nu t); both pressure forms. The
  // projection is exact: the divergence stays at round-off every step.
  for (const std::string form : {"incremental", "non-incremental"})
    {
      std::vector<double> errors;
      for (const unsigned int n : {8u, 16u, 32u})
        {
          FluidParameters p;
          p.extent          = {{2 * M_PI, 2 * M_PI, 2 * M_PI}};
          p.n_cells         = {{n, n, 8}};
          p.imposed_flow    = "periodic box";
          p.reynolds_number = 1.;
          // Small enough that the first-order time error (2e-4 at 1e-3)
          // stays below the 32-cell grid's spatial one.
          p.time_step     = 2e-4;
          p.pressure_form = form;
          StaggeredStepper fluid(MPI_COMM_WORLD, staggered(p));
          fluid.set_velocity([](const std::array<double, 3> &x) {
            return std::array<double, 3>{{std::sin(x[0]) * std::cos(x[1]),
                                          -std::cos(x[0]) * std::sin(x[1]),
                                          0.}};
          });
          double divergence = 0;
          for (unsigned int step = 0; step < 500; ++step)
            {
              fluid.step();
              divergence = std::max(divergence, fluid.max_divergence());
            }
          EXPECT_LT(divergence, 1e-12) << form << ", n = " << n;
          const double decay =
            std::exp(-2. * p.viscosity / p.density() * fluid.time());
          errors.push_back(
            max_error(fluid, [&](const std::array<double, 3> &x) {
              return std::array<double, 3>{
                {decay * std::sin(x[0]) * std::cos(x[1]),
                 -decay * std::cos(x[0]) * std::sin(x[1]),
                 0.}};
            }));
          std::cout << "Taylor-Green, " << form << ", n = " << n
                    << ": max error " << errors.back() << ", max divergence "
                    << divergence << std::endl;
        }
      for (unsigned int k = 0; k + 1 < errors.size(); ++k)
        EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 1.8)
          << form << ": " << errors[k] << " -> " << errors[k + 1];
    }
}

TEST(StaggeredStepper, ProjectionOfAnArbitraryForceIsDivergenceFree)
{
  // A localized force with a rotational and a gradient part (what a
  // membrane spreads) in shear and in planar extension: the corrected
  // velocity's cell fluxes cancel to round-off at every step.
  for (const std::string flow : {"simple shear", "planar extension"})
    {
      FluidParameters p = shear_box(16);
      p.imposed_flow    = flow;
      p.n_cells         = {{16, 16, 12}};
      StaggeredStepper fluid(MPI_COMM_WORLD, p);
      double           moved = 0;
      for (unsigned int n = 0; n < 20; ++n)
        {
          sample(fluid,
                 fluid.reset_force(),
                 [](const std::array<double, 3> &x) {
                   const double r2 =
                     x[0] * x[0] + x[1] * x[1] + 4 * x[2] * x[2];
                   const double g = 100. * std::exp(-8. * r2);
                   return std::array<double, 3>{
                     {g * (x[0] + x[1]), g * (x[1] - x[0]), g * x[2]}};
                 });
          fluid.step();
          EXPECT_LT(fluid.max_divergence(), 1e-11) << flow << ", step " << n;
        }
      // The output's cell divergence is the same discrete divergence, and
      // its cell pressure the unknowns.
      const auto fields = fluid.output_fields();
      ASSERT_NE(fields.cell_divergence, nullptr);
      ASSERT_NE(fields.cell_pressure, nullptr);
      // A vertex's pressure is the mean of its eight cells.
      const auto &cells = *fluid.cell_layout();
      double      mean  = 0;
      for (unsigned int corner = 0; corner < 8; ++corner)
        mean += (*fields.cell_pressure)[cells.index(
          7 + (corner & 1), 7 + ((corner >> 1) & 1), 5 + (corner >> 2))];
      EXPECT_EQ(fields.pressure[fluid.layout().index(8, 8, 6)], mean / 8.);
      double output_divergence = 0;
      for (const double d : *fields.cell_divergence)
        output_divergence = std::max(output_divergence, std::abs(d));
      EXPECT_EQ(output_divergence, fluid.max_divergence()) << flow;
      for (const double u : fluid.velocity_field()[2])
        moved = std::max(moved, std::abs(u));
      EXPECT_GT(moved, 1e-4) << flow; // the force did drive a flow
    }
}

TEST(StaggeredStepper, CgAndFftPressureAgreeToSolverTolerance)
{
  // The same forced shear flow with the direct FFT solve and with CG + ML
  // AMG at a relative tolerance of 1e-10: the velocities agree to the
  // tolerance, and the CG leaves a divergence of the same order.
  std::array<std::vector<double>, 3> fft_velocity;
  for (const std::string solver :
       {"finite difference FFT", "finite difference"})
    {
      FluidParameters p    = shear_box(16);
      p.n_cells            = {{16, 16, 12}};
      p.pressure_solver    = solver;
      p.pressure_tolerance = 1e-10;
      StaggeredStepper fluid(MPI_COMM_WORLD, p);
      unsigned int     iterations = 0;
      double           divergence = 0;
      for (unsigned int n = 0; n < 10; ++n)
        {
          sample(fluid,
                 fluid.reset_force(),
                 [](const std::array<double, 3> &x) {
                   const double g =
                     100. * std::exp(-8. * (x[0] * x[0] + x[1] * x[1]));
                   return std::array<double, 3>{{g * x[0], g * x[1], g * x[2]}};
                 });
          iterations = std::max(iterations, fluid.step().pressure_iterations);
          divergence = std::max(divergence, fluid.max_divergence());
        }
      if (solver == "finite difference FFT")
        {
          fft_velocity = fluid.velocity_field();
          EXPECT_EQ(iterations, 0u);
          continue;
        }
      EXPECT_GT(iterations, 0u);
      EXPECT_LT(divergence, 1e-8);
      double difference = 0, size = 0;
      for (unsigned int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < fft_velocity[c].size(); ++q)
          {
            difference =
              std::max(difference,
                       std::abs(fluid.velocity_field()[c][q] -
                                fft_velocity[c][q]));
            size = std::max(size, std::abs(fft_velocity[c][q]));
          }
      std::cout << "CG + AMG: " << iterations << " iterations, max |div u| "
                << divergence << ", max velocity difference " << difference
                << " of " << size << std::endl;
      EXPECT_LT(difference, 1e-8 * size);
    }
}

TEST(StaggeredStepper, TwoLayerCouetteWithViscosityJump)
{
  // The steady profile at first order (the jump is smeared over a cell by
  // the vertex means).
  const CapsuleTest::TwoLayerCouette exact;
  std::vector<double>                errors;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      FluidParameters p = shear_box(n);
      p.n_cells         = {{8, n, 8}};
      p.time_step       = 0.02;
      StaggeredStepper fluid(MPI_COMM_WORLD, p);
      exact.set_material(fluid, n, p.density());
      for (unsigned int step = 0; step < 400; ++step)
        fluid.step();
      errors.push_back(max_error(fluid, exact));
      std::cout << "two-layer Couette, n = " << n << ": max error "
                << errors.back() << std::endl;
    }
  EXPECT_LT(errors.back(), 0.03);
  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    EXPECT_GT(errors[k] / errors[k + 1], 1.6);
}

TEST(StaggeredStepper, ChannelFlowConvergesToPoiseuille)
{
  // Walls at rest at y = -+1, body force f in x: u = f (1 - y^2) / (2 mu).
  // u sits half a cell off the walls; the ghost's linear reflection makes
  // the steady discrete profile second-order accurate (not exact, as on
  // the vertices).
  std::vector<double> errors;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      FluidParameters p = shear_box(n);
      p.n_cells         = {{8, n, 8}};
      p.imposed_flow    = "channel";
      p.body_force      = {{3., 0., 0.}};
      p.time_step       = 0.05;
      StaggeredStepper fluid(MPI_COMM_SELF, p);
      for (unsigned int step = 0; step < 800; ++step)
        fluid.step();
      errors.push_back(max_error(fluid, [&](const std::array<double, 3> &x) {
        return std::array<double, 3>{
          {3. * (1. - x[1] * x[1]) / (2. * p.viscosity), 0., 0.}};
      }));
      std::cout << "Poiseuille, n = " << n << ": max error " << errors.back()
                << std::endl;
    }
  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 1.8)
      << errors[k] << " -> " << errors[k + 1];
}

TEST(StaggeredStepper, RefusesWhatItDoesNotImplement)
{
  FluidParameters p = shear_box(16);
  p.time_step       = 10.;
  EXPECT_THROW(StaggeredStepper(MPI_COMM_SELF, p), InputError);
  const std::vector<std::pair<std::string, void (*)(FluidParameters &)>>
    changes = {
      {"viscous",
       [](FluidParameters &q) { q.viscous_solver = ViscousSolver::implicit; }},
      {"pressure",
       [](FluidParameters &q) {
         q.pressure_solver = PressureSolver::finite_element;
       }},
      {"form", [](FluidParameters &q) { q.adi_form = AdiForm::velocity; }}};
  for (const auto &[entry, change] : changes)
    {
      FluidParameters q = shear_box(16);
      change(q);
      EXPECT_THROW(q.check(), InputError) << entry;
    }
}
