// Regression: a Neo-Hookean capsule in shear at small capillary number
// (epsilon = 0.0375, lambda = 1, Re = 0.1, box 10 x 10 x 5) on two coarse
// grids. Small-deformation theory: D_xy -> 25 epsilon / 12 = 0.078 and
// theta -> pi/4. Front tracking converges to it at first order in h (the
// kernel smears the membrane over 4h, which acts like a larger capsule):
// measured steady D_xy 0.0997, 0.0952 at 32x32x16, 48x48x24 (0.0902 at
// 64x64x32 with the non-incremental pressure), and 0.0857 (+9.7%) at the
// paper's 96x96x48 (benchmarks/paper_cases.sh). The test asserts the
// trend on the two cheapest grids, and theta/pi between 0.18 and 0.25.
#include <capsule/simulation/front_tracking_simulation.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace Capsule;

namespace
{
  /** Steady D_xy and theta of a run to t = 2 on n x n x n/2 cells. */
  std::pair<double, double>
  run(const unsigned int n, const unsigned int level)
  {
    RunParameters p;
    p.output_folder =
      (std::filesystem::temp_directory_path() / "capsule_shear").string();
    std::filesystem::create_directories(p.output_folder);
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
  const auto   finer  = run(48, 4);
  std::cout << "D_xy " << coarse.first << " (32), " << finer.first
            << " (48); theory " << theory << std::endl;
  EXPECT_GT(coarse.first, theory);
  EXPECT_LT(coarse.first, 1.35 * theory);
  EXPECT_LT(std::abs(finer.first - theory), std::abs(coarse.first - theory));
  for (const auto &r : {coarse, finer})
    {
      EXPECT_GT(r.second / M_PI, 0.18);
      EXPECT_LT(r.second / M_PI, 0.25);
    }
}
