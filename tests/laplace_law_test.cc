// An inflated (prestressed, lambda_0 = 1.05) Neo-Hookean capsule in a
// periodic box of fluid at rest. Its uniform tension tau = tau(lambda_0,
// lambda_0) must be held by a pressure jump p_in - p_out = 2 tau / R
// (Laplace's law). Moderate grid: 32^3 cells over 6R (h = 0.19R), 642
// membrane nodes, Re = 0.1, 400 steps. The jump is the mean pressure at
// |x - c| < R/2 minus that at |x - c| > 2R, against 2 tau / R with tau and
// R = 3V/A of the current shape.
// - Incremental pressure form (the default): within 3% at dt = 5e-4 and
//   2e-3 (measured 0.85% and 0.89%: independent of dt); the spurious
//   velocity decays (by 28% over the 400 steps at dt = 2e-3) and stays
//   below 1% of tau / mu.
// - Non-incremental form: within 3% at the paper's dt = 5e-4 (0.7%), but 6%
//   low at dt = 2e-3: its pressure is the physical one smoothed by
//   (1 - nu dt Lap)^-1 (the force enters before the implicit viscous
//   sweeps), over sqrt(nu dt) = 0.14R here. Its spurious velocity does not
//   decay: the approximate projection of the whole pressure each step
//   leaks volume out of the capsule at a steady rate (radius -0.2% per
//   unit time), and that leak is the flow that remains.
// - No checkerboard in either: the share of the odd-even mode
//   (-1)^(i+j+k) in the pressure (LatticeLayout::checkerboard) stays below
//   1e-3, where a decoupled collocated pressure gives a share of order 1.
#include <capsule/fluid/lattice/projection_stepper.h>
#include <capsule/membrane/constitutive_law.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  struct Outcome
  {
    double jump, laplace, tau, early_speed, late_speed, checkerboard;
  };

  double
  max_speed(const ProjectionStepper &fluid)
  {
    const auto &u = fluid.velocity_field();
    double      s = 0;
    for (std::size_t q = 0; q < u[0].size(); ++q)
      s = std::max(s,
                   std::sqrt(u[0][q] * u[0][q] + u[1][q] * u[1][q] +
                             u[2][q] * u[2][q]));
    return s;
  }

  /** 400 steps of the inflated capsule at rest with time step @p dt. */
  Outcome
  run(const double dt, const std::string &form)
  {
    RunParameters p;
    p.output_folder             = CapsuleTest::scratch_folder("laplace");
    p.membrane.icosphere_level  = 3;
    p.membrane.capillary_number = 0.5;
    p.membrane.prestretch       = 1.05;
    p.fluid.imposed_flow        = "periodic box";
    p.fluid.extent              = {{6., 6., 6.}};
    p.fluid.n_cells             = {{32, 32, 32}};
    p.fluid.time_step           = dt;
    p.fluid.pressure_solver     = "finite difference FFT";
    p.fluid.pressure_form       = form;
    p.front_tracking.fluid_output_interval = 0.;
    FrontTrackingSimulation simulation(p);
    const auto &fluid =
      dynamic_cast<const ProjectionStepper &>(simulation.fluid());

    Outcome o;
    for (unsigned int n = 1; n <= 400; ++n)
      {
        simulation.step();
        if (n == 10)
          o.early_speed = max_speed(fluid);
      }
    o.late_speed = max_speed(fluid);

    const ShellMesh       &mesh = simulation.membrane();
    const ShapeDiagnostics shape(mesh, mesh.current_positions);
    const double           radius  = 3. * shape.volume / shape.area;
    const double           stretch = std::sqrt(
      shape.area / ShapeDiagnostics(mesh, mesh.reference_positions()).area);
    o.tau = ConstitutiveLaw::create(p.membrane)->tensions(stretch, stretch)[0];
    o.laplace = 2. * o.tau / radius;

    const LatticeLayout &layout   = fluid.layout();
    const auto          &pressure = fluid.output_fields().pressure;
    double               inside = 0, outside = 0;
    unsigned int         n_inside = 0, n_outside = 0;
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          {
            const auto   x = fluid.position(i, j, k);
            const double r =
              (Eigen::Vector3d(x[0], x[1], x[2]) - shape.centroid).norm();
            const double q = pressure[layout.index(i, j, k)];
            if (r < 0.5)
              inside += q, ++n_inside;
            else if (r > 2.)
              outside += q, ++n_outside;
          }
    o.jump         = inside / n_inside - outside / n_outside;
    o.checkerboard = layout.checkerboard(pressure.data());
    std::cout << form << ", dt " << dt << ": pressure jump " << o.jump
              << ", Laplace 2 tau / R " << o.laplace << " (tau " << o.tau
              << ", R " << radius << ", stretch " << stretch << "); max |u| "
              << o.early_speed << " at step 10, " << o.late_speed
              << " at step 400; checkerboard share " << o.checkerboard
              << std::endl;
    return o;
  }
} // namespace

TEST(LaplaceLaw, InflatedCapsuleAtRest)
{
  for (const double dt : {5e-4, 2e-3})
    {
      const Outcome o = run(dt, "incremental");
      EXPECT_NEAR(o.jump / o.laplace, 1., 0.03) << dt;
      EXPECT_LT(o.checkerboard, 1e-3) << dt;
      EXPECT_LT(o.late_speed, 1e-2 * o.tau) << dt;
      if (dt == 2e-3)
        {
          EXPECT_LT(o.late_speed, 0.85 * o.early_speed);
        }
    }
}

TEST(LaplaceLaw, NonIncrementalPressureIsSmoothedOverSqrtNuDt)
{
  const Outcome paper = run(5e-4, "non-incremental");
  EXPECT_NEAR(paper.jump / paper.laplace, 1., 0.03);
  EXPECT_LT(paper.checkerboard, 1e-3);
  const Outcome coarse = run(2e-3, "non-incremental");
  EXPECT_GT(std::abs(coarse.jump / coarse.laplace - 1.),
            2. * std::abs(paper.jump / paper.laplace - 1.));
  EXPECT_LT(coarse.checkerboard, 1e-3);
}
