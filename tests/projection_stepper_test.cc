// The finite-difference projection step: exact and analytic flows, the
// divergence left by the approximate projection, refused time steps.
#include <capsule/base/input_error.h>
#include <capsule/fluid/lattice/projection_stepper.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace Capsule;

namespace
{
  FluidParameters
  shear_box(const unsigned int n)
  {
    FluidParameters p;
    p.extent             = {{2., 2., 1.}};
    p.n_cells            = {{n, n, n / 2}};
    p.imposed_flow       = "simple shear";
    p.reynolds_number    = 1.;
    p.time_step          = 1e-3;
    p.pressure_tolerance = 1e-12;
    return p;
  }

  /** Couette flow started from rest: the walls at y = -+1 move with -+1,
   * the fluid between them is at rest. */
  std::array<double, 3>
  couette_start(const std::array<double, 3> &x)
  {
    const double y = x[1];
    return {{y < -1. + 1e-9 ? -1. : y > 1. - 1e-9 ? 1. : 0., 0., 0.}};
  }

  /** Max over the lattice of |u_c - exact_c(x, t)|. */
  template <typename Exact>
  double
  max_error(const ProjectionStepper &fluid, const Exact &exact)
  {
    const auto &l     = fluid.layout();
    double      error = 0;
    for (unsigned int k = 0; k < l.n_points(2); ++k)
      for (unsigned int j = 0; j < l.n_points(1); ++j)
        for (unsigned int i = 0; i < l.n_points(0); ++i)
          {
            const auto u = exact(fluid.position(i, j, k));
            for (unsigned int c = 0; c < 3; ++c)
              error =
                std::max(error,
                         std::abs(fluid.velocity_field()[c][l.index(i, j, k)] -
                                  u[c]));
          }
    return error;
  }
} // namespace

/** A fluid at rest in a periodic box of side 2 pi (n x n x 8 cells),
 * Re = 1. */
FluidParameters
periodic_box(const unsigned int n,
             const std::string &solver,
             const std::string &form)
{
  FluidParameters p;
  p.pressure_solver = solver;
  p.pressure_form   = form;
  p.extent          = {{2 * M_PI, 2 * M_PI, 2 * M_PI}};
  p.n_cells         = {{n, n, 8}};
  p.imposed_flow    = "periodic box";
  p.reynolds_number = 1.;
  return p;
}

const std::vector<std::string> pressure_solvers = {"finite difference",
                                                   "finite element"};

TEST(ProjectionStepper, SteadyCouetteIsKeptToRoundOff)
{
  struct Case
  {
    std::string solver, viscous, preconditioner;
  };
  for (const auto &c :
       std::vector<Case>{{"finite difference", "ADI", "AMG"},
                         {"finite element", "ADI", "AMG"},
                         {"finite element", "ADI", "FFT"},
                         {"finite difference", "implicit", "AMG"},
                         {"finite element", "implicit", "AMG"},
                         {"finite element", "implicit finite element", "AMG"}})
    {
      FluidParameters p         = shear_box(16);
      p.pressure_solver         = c.solver;
      p.viscous_solver          = c.viscous;
      p.pressure_preconditioner = c.preconditioner;
      ProjectionStepper fluid(MPI_COMM_WORLD, p);
      const std::string name =
        c.solver + ", " + c.viscous + ", " + c.preconditioner;
      for (unsigned int n = 0; n < 100; ++n)
        {
          fluid.step();
          EXPECT_LT(fluid.max_divergence(), 1e-12) << name;
        }
      EXPECT_LT(max_error(fluid,
                          [](const std::array<double, 3> &x) {
                            return std::array<double, 3>{{x[1], 0., 0.}};
                          }),
                1e-12)
        << name;
    }
}

TEST(ProjectionStepper, CouetteBetweenWallsInYAndZ)
{
  // 'Periodic directions = x': the z faces become walls carrying the
  // imposed shear u = y; the linear profile stays steady to round-off.
  for (const std::string viscous :
       {"ADI", "implicit", "implicit finite element"})
    {
      FluidParameters p     = shear_box(16);
      p.periodic_directions = "x";
      p.viscous_solver      = viscous;
      ProjectionStepper fluid(MPI_COMM_WORLD, p);
      ASSERT_FALSE(fluid.layout().is_periodic(2));
      for (unsigned int n = 0; n < 50; ++n)
        fluid.step();
      EXPECT_LT(max_error(fluid,
                          [](const std::array<double, 3> &x) {
                            return std::array<double, 3>{{x[1], 0., 0.}};
                          }),
                1e-12)
        << viscous;
    }
}

/** A 3D flow in a periodic box (Taylor-Green modes in x-y plus a z shear
 * wave) where the ADI splitting error is non-zero, advanced to t = 0.2:
 * u_x at the lattice points. */
std::vector<double>
mixed_flow(const std::string &viscous, const double dt, const unsigned int n)
{
  FluidParameters p;
  p.extent             = {{2 * M_PI, 2 * M_PI, 2 * M_PI}};
  p.n_cells            = {{n, n, n}};
  p.imposed_flow       = "periodic box";
  p.reynolds_number    = 0.2;
  p.time_step          = dt;
  p.viscous_solver     = viscous;
  p.pressure_tolerance = 1e-12;
  ProjectionStepper fluid(MPI_COMM_SELF, p);
  fluid.set_velocity([](const std::array<double, 3> &x) {
    return std::array<double, 3>{
      {std::sin(x[0]) * std::cos(x[1]) + std::sin(x[2]) * std::cos(x[1]),
       -std::cos(x[0]) * std::sin(x[1]),
       0.}};
  });
  while (fluid.time() < 0.2 - 1e-12)
    fluid.step();
  return fluid.velocity_field()[0];
}

double
max_difference(const std::vector<double> &a, const std::vector<double> &b)
{
  double max = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    max = std::max(max, std::abs(a[n] - b[n]));
  return max;
}

TEST(ProjectionStepper, AdiAndImplicitAgreeToFirstOrderInTime)
{
  // The ADI - implicit difference after a fixed time must halve with the
  // time step.
  const auto run = [](const std::string &viscous, const double dt) {
    return mixed_flow(viscous, dt, 16);
  };
  std::vector<double> differences;
  for (const double dt : {0.02, 0.01, 0.005})
    {
      differences.push_back(
        max_difference(run("ADI", dt), run("implicit", dt)));
      std::cout << "ADI - implicit, dt = " << dt << ": " << differences.back()
                << std::endl;
    }
  EXPECT_GT(differences[0], 1e-6); // the splitting error is really there
  for (unsigned int k = 0; k + 1 < differences.size(); ++k)
    EXPECT_GT(std::log2(differences[k] / differences[k + 1]), 0.9);
}

TEST(ProjectionStepper, AdiDeltaFormSteadyStateHasNoSplittingError)
{
  // A steady forced flow u = (U sin y sin z, 0, 0) in a periodic box at a
  // viscous number nu dt / h^2 = 5: the discrete steady state of the 7-point
  // operator is U = f / (mu lambda_h), lambda_h = 2 (4 / h^2) sin^2(h / 2).
  // The delta form reaches it to round-off; the paper's form (sweeps on u)
  // adds dt nu D_y D_z u to the operator, an O(nu dt / h^2) error.
  const auto steady_error = [](const std::string &form) {
    FluidParameters p =
      periodic_box(16, "finite difference FFT", "incremental");
    p.n_cells      = {{8, 16, 16}};
    p.adi_form     = form;
    const double h = 2 * M_PI / 16;
    p.time_step    = 5. * h * h * p.reynolds_number / p.viscosity;
    ProjectionStepper fluid(MPI_COMM_SELF, p);
    const auto       &l     = fluid.layout();
    auto             &force = fluid.reset_force();
    for (unsigned int k = 0; k < l.n_points(2); ++k)
      for (unsigned int j = 0; j < l.n_points(1); ++j)
        for (unsigned int i = 0; i < l.n_points(0); ++i)
          {
            const auto x               = fluid.position(i, j, k);
            force[0][l.index(i, j, k)] = std::sin(x[1]) * std::sin(x[2]);
          }
    for (unsigned int step = 0; step < 200; ++step)
      fluid.step();
    const double lambda = 2. * 4. / (h * h) * std::pow(std::sin(h / 2.), 2);
    return max_error(fluid, [&](const std::array<double, 3> &x) {
      return std::array<double, 3>{
        {std::sin(x[1]) * std::sin(x[2]) / (p.viscosity * lambda), 0., 0.}};
    });
  };
  const double delta = steady_error("increment"),
               paper = steady_error("velocity");
  std::cout << "steady error at nu dt / h^2 = 5: delta form " << delta
            << ", velocity form " << paper << std::endl;
  EXPECT_LT(delta, 1e-12);
  EXPECT_GT(paper, 0.1 * 0.5); // U ~ 0.5: the split operator is far off
}

TEST(ProjectionStepper, FiniteElementAndLatticeViscousAgreeToSecondOrder)
{
  // The Q1 (27-point) and the 7-point implicit operators are both second
  // order: on the same flow their difference falls as h^2.
  std::vector<double> differences;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      differences.push_back(
        max_difference(mixed_flow("implicit", 0.01, n),
                       mixed_flow("implicit finite element", 0.01, n)));
      std::cout << "implicit - implicit finite element, n = " << n << ": "
                << differences.back() << std::endl;
    }
  EXPECT_GT(differences[0], 1e-6); // the operators really differ
  for (unsigned int k = 0; k + 1 < differences.size(); ++k)
    EXPECT_GT(std::log2(differences[k] / differences[k + 1]), 1.8);
}

TEST(ProjectionStepper, StartUpCouetteConvergesAtSecondOrderInSpace)
{
  // Walls at y = -+1 set in motion with -+1 at t = 0 from rest:
  // u = y - sum_n 2 (-1)^(n+1)/(n pi) sin(n pi y) exp(-nu n^2 pi^2 t).
  const double t_end = 0.05;
  for (const auto &solver : pressure_solvers)
    {
      std::vector<double> errors;
      for (const unsigned int n : {8u, 16u, 32u})
        {
          FluidParameters p = shear_box(n);
          p.pressure_solver = solver;
          p.n_cells         = {{8, n, 8}};
          p.time_step       = 1e-4;
          ProjectionStepper fluid(MPI_COMM_WORLD, p);
          fluid.set_velocity(couette_start);
          while (fluid.time() < t_end - 1e-12)
            fluid.step();

          const double nu = p.viscosity / p.density();
          errors.push_back(
            max_error(fluid, [&](const std::array<double, 3> &x) {
              double u = x[1];
              for (unsigned int m = 1; m < 200; ++m)
                u -= 2. * (m % 2 ? 1. : -1.) / (m * M_PI) *
                     std::sin(m * M_PI * x[1]) *
                     std::exp(-nu * m * m * M_PI * M_PI * fluid.time());
              return std::array<double, 3>{{u, 0., 0.}};
            }));
          std::cout << "start-up Couette, " << solver << ", n = " << n
                    << ": max error " << errors.back() << std::endl;
        }
      for (unsigned int k = 0; k + 1 < errors.size(); ++k)
        EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 1.8)
          << solver << ": " << errors[k] << " -> " << errors[k + 1];
    }
}

TEST(ProjectionStepper, StartUpCouetteFirstOrderInTime)
{
  // Same flow on one grid: the error against a run at a 16x smaller step
  // isolates the time discretization error.
  const auto run = [](const double dt) {
    FluidParameters p = shear_box(8);
    p.n_cells         = {{8, 8, 8}};
    p.time_step       = dt;
    ProjectionStepper fluid(MPI_COMM_SELF, p);
    fluid.set_velocity(couette_start);
    while (fluid.time() < 0.1 - 1e-12)
      fluid.step();
    return fluid.velocity_field()[0];
  };
  const auto          reference = run(1.25e-4);
  std::vector<double> errors;
  for (const double dt : {2e-3, 1e-3, 5e-4})
    {
      const auto u     = run(dt);
      double     error = 0;
      for (std::size_t n = 0; n < u.size(); ++n)
        error = std::max(error, std::abs(u[n] - reference[n]));
      errors.push_back(error);
      std::cout << "start-up Couette dt = " << dt << ": max difference "
                << error << std::endl;
    }
  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 0.9)
      << errors[k] << " -> " << errors[k + 1];
}

TEST(ProjectionStepper, TaylorGreenVortexDecay)
{
  // u = sin x cos y, v = -cos x sin y in a periodic box of side 2 pi: an
  // exact Navier-Stokes solution decaying as exp(-2 nu t); the pressure
  // balances the convection. Both pressure forms.
  for (const std::string form : {"incremental", "non-incremental"})
    for (const auto &solver : pressure_solvers)
      {
        std::vector<double> errors, divergences;
        for (const unsigned int n : {8u, 16u, 32u})
          {
            FluidParameters p    = periodic_box(n, solver, form);
            p.time_step          = 1e-3;
            p.pressure_tolerance = 1e-12;
            ProjectionStepper fluid(MPI_COMM_WORLD, p);
            fluid.set_velocity([](const std::array<double, 3> &x) {
              return std::array<double, 3>{{std::sin(x[0]) * std::cos(x[1]),
                                            -std::cos(x[0]) * std::sin(x[1]),
                                            0.}};
            });
            double max_divergence = 0;
            for (unsigned int step = 0; step < 100; ++step)
              {
                fluid.step();
                const double d = fluid.max_divergence();
                if (step >= 50)
                  max_divergence = std::max(max_divergence, d);
              }
            divergences.push_back(max_divergence);
            const double decay =
              std::exp(-2. * p.viscosity / p.density() * fluid.time());
            errors.push_back(
              max_error(fluid, [&](const std::array<double, 3> &x) {
                return std::array<double, 3>{
                  {decay * std::sin(x[0]) * std::cos(x[1]),
                   -decay * std::cos(x[0]) * std::sin(x[1]),
                   0.}};
              }));
            std::cout << "Taylor-Green, " << form << ", " << solver
                      << ", n = " << n << ": max error " << errors.back()
                      << ", max divergence " << max_divergence << std::endl;
          }
        for (unsigned int k = 0; k + 1 < errors.size(); ++k)
          EXPECT_GT(std::log2(errors[k] / errors[k + 1]), 1.8)
            << solver << ": " << errors[k] << " -> " << errors[k + 1];
        // What the approximate projection leaves after the start-up (steps
        // 50-100; the first steps build the pressure up from zero), for both
        // discretizations: incremental 3.3e-6, 9.5e-7, 2.5e-7 (order 1.8,
        // 1.9); non-incremental, which projects the whole pressure gradient
        // each step, 100 times more.
        EXPECT_LT(divergences.back(), form == "incremental" ? 1e-6 : 1e-4)
          << form << ", " << solver;
        for (unsigned int k = 0; k + 1 < divergences.size(); ++k)
          EXPECT_GT(std::log2(divergences[k] / divergences[k + 1]), 1.6)
            << form << ", " << solver;
      }
}

TEST(ProjectionStepper, TwoLayerCouetteWithViscosityJump)
{
  // mu1 for y < 0, mu2 for y > 0 between the shear walls (velocity -+1 at
  // y = -+1): steady piecewise-linear profile with mu1 u'_1 = mu2 u'_2.
  // First order under refinement (the jump is smeared over one cell; see
  // adi_viscous_step_test), for all three viscous solvers.
  const double mu1 = 1., mu2 = 4.;
  const double slope1 = 2. / (1. + mu1 / mu2), slope2 = slope1 * mu1 / mu2;
  for (const std::string viscous :
       {"ADI", "implicit", "implicit finite element"})
    {
      std::vector<double> errors;
      for (const unsigned int n : {8u, 16u, 32u})
        {
          FluidParameters p = shear_box(n);
          p.n_cells         = {{8, n, 8}};
          p.viscous_solver  = viscous;
          p.time_step       = 0.02;
          ProjectionStepper fluid(MPI_COMM_SELF, p);
          // mu1 below y = 0 (indicator 1), mu2 above, their mean on it.
          const auto         &l = fluid.layout();
          std::vector<double> indicator(l.size());
          for (unsigned int k = 0; k < l.n_points(2); ++k)
            for (unsigned int j = 0; j < l.n_points(1); ++j)
              for (unsigned int i = 0; i < l.n_points(0); ++i)
                {
                  const double y = fluid.position(i, j, k)[1];
                  indicator[l.index(i, j, k)] = y < 0 ? 1. : y > 0 ? 0. : 0.5;
                }
          fluid.set_material(MaterialModel(mu2, p.density(), mu1 / mu2, 1.),
                             indicator);
          for (unsigned int step = 0; step < 400; ++step)
            fluid.step();
          errors.push_back(
            max_error(fluid, [&](const std::array<double, 3> &x) {
              const double y = x[1];
              return std::array<double, 3>{
                {y < 0 ? -1. + slope1 * (y + 1.) : 1. - slope2 * (1. - y),
                 0.,
                 0.}};
            }));
          std::cout << "two-layer Couette, " << viscous << ", n = " << n
                    << ": max error " << errors.back() << std::endl;
        }
      EXPECT_LT(errors.back(), 0.03) << viscous;
      for (unsigned int k = 0; k + 1 < errors.size(); ++k)
        EXPECT_GT(errors[k] / errors[k + 1], 1.6) << viscous;
    }
}

TEST(ProjectionStepper, ChannelFlowReachesPoiseuille)
{
  // Walls at rest at y = -+1, body force f in x: u = f (1 - y^2) / (2 mu).
  // The 3-point second difference is exact for the parabola, so the steady
  // discrete solution is exact up to the solver tolerance.
  FluidParameters p = shear_box(16);
  p.n_cells         = {{8, 16, 8}};
  p.imposed_flow    = "channel";
  p.body_force      = {{3., 0., 0.}};
  p.time_step       = 0.05;
  ProjectionStepper fluid(MPI_COMM_SELF, p);
  for (unsigned int step = 0; step < 400; ++step)
    fluid.step();
  EXPECT_LT(max_error(fluid,
                      [&](const std::array<double, 3> &x) {
                        return std::array<double, 3>{
                          {3. * (1. - x[1] * x[1]) / (2. * p.viscosity),
                           0.,
                           0.}};
                      }),
            1e-9);
}

TEST(ProjectionStepper, NoCheckerboardAtThePapersTimeStep)
{
  // A steady radial force on a shell r ~ 1 (what an inflated capsule
  // spreads) at the paper's Re = 0.1 and gamma_dot dt = 5e-4: the pressure
  // balancing it must stay smooth. Measured checkerboard share 1e-13 (FD)
  // and 1e-10 (FE); a decoupled odd-even pressure would give order 1.
  for (const std::string solver : {"finite difference FFT", "finite element"})
    {
      FluidParameters p;
      p.n_cells         = {{32, 32, 16}};
      p.pressure_solver = solver;
      ProjectionStepper fluid(MPI_COMM_SELF, p);
      const auto       &l     = fluid.layout();
      auto             &force = fluid.reset_force();
      for (unsigned int k = 0; k < l.n_points(2); ++k)
        for (unsigned int j = 0; j < l.n_points(1); ++j)
          for (unsigned int i = 0; i < l.n_points(0); ++i)
            {
              const auto   x = fluid.position(i, j, k);
              const double r =
                std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
              const double g = 10. * std::exp(-std::pow((r - 1.) / 0.4, 2));
              for (unsigned int c = 0; c < 3; ++c)
                force[c][l.index(i, j, k)] = r > 0 ? -g * x[c] / r : 0.;
            }
      for (unsigned int step = 0; step < 100; ++step)
        fluid.step();
      const auto  &pressure = fluid.output_fields().pressure;
      const double share    = l.checkerboard(pressure.data());
      std::cout << solver << ": checkerboard share " << share << std::endl;
      EXPECT_LT(share, 1e-6) << solver;
      // The pressure is really there: inside higher than outside.
      const double centre = pressure[l.index(16, 16, 8)];
      const double corner = pressure[l.index(0, 16, 0)];
      EXPECT_GT(centre - corner, 1.) << solver;
    }
}

TEST(ProjectionStepper, VariableDensityHydrostaticBalance)
{
  // A body force f = grad phi on a fluid of density rho(x) = rho_c (1 +
  // 0.5 sin x sin y) in a periodic box of side 2 pi: the exact solution is
  // rest, u = 0, p = phi, for any density. With the incremental form the
  // pressure term sees rho(x) (the old pressure's gradient is divided by it
  // in the predictor): the flow left is the discretization error of f
  // against the discrete gradient, second order. The non-incremental form
  // projects with the constant rho_c only, and the non-gradient part of
  // f / rho drives a flow that does not shrink under refinement. Measured
  // max |u| at 16 and 32 cells: 0.0127, 0.0031 (incremental, order 2.0);
  // 0.156, 0.150 (non-incremental).
  const auto run = [](const std::string &form, const unsigned int n) {
    FluidParameters p = periodic_box(n, "finite difference FFT", form);
    p.time_step       = 1e-2;
    ProjectionStepper   fluid(MPI_COMM_WORLD, p);
    const auto         &l     = fluid.layout();
    auto               &force = fluid.reset_force();
    std::vector<double> indicator(l.size());
    for (unsigned int k = 0; k < l.n_points(2); ++k)
      for (unsigned int j = 0; j < l.n_points(1); ++j)
        for (unsigned int i = 0; i < l.n_points(0); ++i)
          {
            const auto        x = fluid.position(i, j, k);
            const std::size_t q = l.index(i, j, k);
            // phi = cos x cos 2y
            force[0][q] = -std::sin(x[0]) * std::cos(2 * x[1]);
            force[1][q] = -2 * std::cos(x[0]) * std::sin(2 * x[1]);
            force[2][q] = 0;
            // rho = rho_c (1 + 0.5 I), I = sin x sin y.
            indicator[q] = std::sin(x[0]) * std::sin(x[1]);
          }
    fluid.set_material(MaterialModel(p.viscosity, p.density(), 1., 1.5),
                       indicator);
    for (unsigned int step = 0; step < 300; ++step)
      fluid.step();
    return max_error(fluid, [](const std::array<double, 3> &) {
      return std::array<double, 3>{{0., 0., 0.}};
    });
  };
  std::vector<double> incremental;
  for (const unsigned int n : {16u, 32u})
    incremental.push_back(run("incremental", n));
  std::vector<double> non_incremental;
  for (const unsigned int n : {16u, 32u})
    non_incremental.push_back(run("non-incremental", n));
  std::cout << "hydrostatic balance, max |u| at 16, 32 cells: incremental "
            << incremental[0] << ", " << incremental[1] << "; non-incremental "
            << non_incremental[0] << ", " << non_incremental[1] << std::endl;
  EXPECT_GT(std::log2(incremental[0] / incremental[1]), 1.8);
  EXPECT_LT(incremental[1], 0.05 * non_incremental[1]);
  EXPECT_GT(non_incremental[1], 0.5 * non_incremental[0]);
}

TEST(ProjectionStepper, TooLargeTimeStepIsRefused)
{
  FluidParameters p = shear_box(16);
  p.time_step       = 1.;
  try
    {
      ProjectionStepper fluid(MPI_COMM_WORLD, p);
      ADD_FAILURE() << "accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Time step"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos);
    }
}

TEST(ProjectionStepper, NonFiniteForceStopsTheStepWithTheStateKept)
{
  // A NaN in the force (a membrane gone unstable) must not reach the saved
  // state: the step throws naming the quantity, and the velocity and time
  // are those of the last good step, for every pressure solver.
  for (const auto &solver : {"finite difference", "finite element"})
    {
      FluidParameters p = shear_box(16);
      p.pressure_solver = solver;
      ProjectionStepper fluid(MPI_COMM_SELF, p);
      for (unsigned int n = 0; n < 3; ++n)
        fluid.step();
      const auto   before = fluid.velocity_field();
      const double t      = fluid.time();
      fluid.reset_force()[1][fluid.layout().index(8, 8, 4)] =
        std::numeric_limits<double>::quiet_NaN();
      try
        {
          fluid.step();
          ADD_FAILURE() << solver << ": the step did not throw";
        }
      catch (const std::runtime_error &e)
        {
          EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos)
            << e.what();
        }
      EXPECT_EQ(fluid.time(), t) << solver;
      for (unsigned int c = 0; c < 3; ++c)
        EXPECT_EQ(fluid.velocity_field()[c], before[c]) << solver;
      // The kept state steps on once the force is sound again.
      fluid.reset_force();
      fluid.step();
      EXPECT_LT(fluid.max_divergence(), 1e-6) << solver;
    }
}
