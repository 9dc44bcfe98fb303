// Regression: the small-deformation limit. First a Neo-Hookean capsule in
// shear at small capillary number
// (epsilon = 0.0375, lambda = 1, Re = 0.1, box 10 x 10 x 5) on three coarse
// grids. Small-deformation theory: D_xy -> 25 epsilon / 12 = 0.0781 and
// theta -> pi/4. Front tracking converges to it at first order in h: the
// kernel smears the membrane over 4h, and the capsule acts as one larger
// by about h (the excess is 0.9-1.0 h / R on every grid). Measured D_xy at
// t = 2: 0.0997, 0.0952, 0.0907 at 32x32x16, 48x48x24, 64x64x32 (+28%,
// +22%, +16%); the first-order limit from the two finer grids is 0.0774
// (-0.9%). At the paper's 96x96x48, D_xy = 0.0857 (+9.7%), and the limit
// from 64 and 96 is 0.0767 (benchmarks/paper_cases.sh). The test asserts
// the monotone approach, the limit within 10% of the theory, and theta/pi
// between 0.18 and 0.25.
#include <capsule/simulation/front_tracking_simulation.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  /** Steady D_xy and theta of a run to t = 2 on n x n x n/2 cells. */
  std::pair<double, double>
  run(const unsigned int n, const unsigned int level)
  {
    RunParameters p;
    p.output_folder             = CapsuleTest::scratch_folder("shear");
    p.membrane.icosphere_level  = level;
    p.membrane.capillary_number = 0.0375;
    p.fluid.n_cells             = {{n, n, n / 2}};
    p.fluid.time_step           = 2e-3;
    p.fluid.pressure_solver     = "finite difference FFT";
    FrontTrackingSimulation simulation(p);
    while (simulation.fluid().time() < 2. - 1e-9)
      simulation.step();
    const auto s = simulation.sample();
    return {s.taylor_deformation, s.theta};
  }
} // namespace

TEST(CapsuleShear, SmallDeformationLimitIsApproachedUnderRefinement)
{
  const double theory = 25. * 0.0375 / 12.;
  const auto   coarse = run(32, 3);
  const auto   medium = run(48, 4);
  const auto   fine   = run(64, 4);
  // First order in h = 10 / n: the limit from the two finer grids.
  const double h_medium = 10. / 48, h_fine = 10. / 64;
  const double limit =
    fine.first - (medium.first - fine.first) / (h_medium - h_fine) * h_fine;
  std::cout << "D_xy " << coarse.first << " (32), " << medium.first << " (48), "
            << fine.first << " (64); first-order limit " << limit << "; theory "
            << theory << std::endl;
  EXPECT_GT(coarse.first, theory);
  EXPECT_LT(coarse.first, 1.35 * theory);
  EXPECT_LT(fine.first, medium.first);
  EXPECT_LT(medium.first, coarse.first);
  EXPECT_LT(std::abs(limit - theory), 0.1 * theory);
  for (const auto &r : {coarse, medium, fine})
    {
      EXPECT_GT(r.second / M_PI, 0.18);
      EXPECT_LT(r.second / M_PI, 0.25);
    }
}

namespace
{
  /** D_xy / epsilon of the Stokes-limit case (epsilon = 0.02, Re = 0.01,
   * finite element pressure, delta-form ADI) on n x n x n/2 cells: the mean
   * of the samples every 50 steps over t in [0.55, 0.8], after the
   * membrane's relaxation (about 10 epsilon per e-fold). @p staggered: the
   * staggered grid with the FFT pressure and the divergence-conforming
   * kernel instead; @p volume_ratio receives V/V0 at the end. */
  double
  stokes_limit_run(const unsigned int n,
                   const unsigned int level,
                   const bool         staggered    = false,
                   double            *volume_ratio = nullptr)
  {
    RunParameters p;
    p.output_folder             = CapsuleTest::scratch_folder("shear_stokes");
    p.membrane.icosphere_level  = level;
    p.membrane.capillary_number = 0.02;
    p.fluid.n_cells             = {{n, n, n / 2}};
    p.fluid.reynolds_number     = 0.01;
    p.fluid.time_step           = 1e-3;
    p.fluid.pressure_solver     = "finite element";
    p.fluid.pressure_preconditioner = "FFT";
    if (staggered)
      {
        p.fluid.grid_arrangement = "staggered";
        p.fluid.pressure_solver  = "finite difference FFT";
        p.front_tracking.kernel  = "divergence-conforming B-spline";
      }
    FrontTrackingSimulation simulation(p);
    double                  sum     = 0;
    unsigned int            samples = 0;
    while (simulation.fluid().time() < 0.8 - 1e-9)
      {
        simulation.step();
        if (simulation.n_steps() % 50 == 0 &&
            simulation.fluid().time() > 0.55 - 1e-9)
          {
            sum += simulation.sample().taylor_deformation;
            ++samples;
          }
      }
    if (volume_ratio)
      *volume_ratio = simulation.sample().volume_ratio;
    return sum / samples / 0.02;
  }
} // namespace

TEST(CapsuleShear, StokesLimitExtrapolatesToTheFirstOrderTheory)
{
  // Barthes-Biesel: D_xy / epsilon -> 25/12 as epsilon -> 0. Two grids
  // with the membrane edge at the same fraction of h (0.48: level 3 at 32
  // cells, level 4 at 64) and the first-order extrapolation in h. The
  // tolerance is the sum of what was measured to separate this number from
  // the theory (doc/validation_small_deformation.md): the second-order
  // term at epsilon = 0.02 (-1.7%), the 10 x 10 x 5 box (+1.3% against
  // a box twice as large), the window before full relaxation and the
  // drift (+1%: 2.333 against the drift-free 2.308 at 64 cells), and the
  // two-grid extrapolation (2%: 32/64 gives 2.126, 64/128 gives 2.086):
  // 6.0%.
  // Measured: 2.536 (32), 2.331 (64), limit 2.126 (+2.0%). The paper's
  // form of the ADI gives 2.537, 2.515 and a limit of 2.493 (+20%).
  const double coarse = stokes_limit_run(32, 3);
  const double fine   = stokes_limit_run(64, 4);
  const double limit  = 2. * fine - coarse;
  const double theory = 25. / 12.;
  std::cout << "D_xy/eps " << coarse << " (32), " << fine
            << " (64); first-order limit " << limit << "; theory " << theory
            << std::endl;
  EXPECT_GT(coarse, fine);
  EXPECT_GT(fine, theory);
  EXPECT_LT(std::abs(limit / theory - 1.), 0.06);
}

TEST(CapsuleShear, StaggeredStokesLimitWithTheDivergenceConformingKernel)
{
  // The same limit on the staggered grid with the divergence-conforming
  // kernel, membrane edge near h (level 2 at 32 cells, 3 at 64). Its
  // three-grid order is 1.30 to 1.46 (32/64/128, 64/96/128 cells;
  // doc/validation_small_deformation.md), so the first-order limit of two
  // grids undershoots the Richardson one by 2.4% (2.051 against 2.101 from
  // the drift-free fits); the box raises D_xy/eps by 1.1%, the second-order
  // term and the window change it by 0.1% and 0.3%: 3.9%, hence 4%.
  // Measured: 2.362 (32), 2.208 (64), limit 2.053 (-1.4%). The capsule
  // keeps its volume (the interpolated velocity is divergence-free):
  // |V/V0 - 1| < 1e-3 (measured 1.4e-4 and 1.8e-4 at t = 0.8).
  double       coarse_volume = 0, fine_volume = 0;
  const double coarse = stokes_limit_run(32, 2, true, &coarse_volume);
  const double fine   = stokes_limit_run(64, 3, true, &fine_volume);
  const double limit  = 2. * fine - coarse;
  const double theory = 25. / 12.;
  std::cout << "D_xy/eps " << coarse << " (32), " << fine
            << " (64); first-order limit " << limit << "; theory " << theory
            << "; V/V0 - 1 " << coarse_volume - 1 << ", " << fine_volume - 1
            << std::endl;
  EXPECT_GT(coarse, fine);
  EXPECT_GT(fine, theory);
  EXPECT_LT(std::abs(limit / theory - 1.), 0.04);
  EXPECT_LT(std::abs(coarse_volume - 1.), 1e-3);
  EXPECT_LT(std::abs(fine_volume - 1.), 1e-3);
}
