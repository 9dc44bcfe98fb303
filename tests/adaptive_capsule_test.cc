// The whole capsule simulation on the adaptive mesh (Grid arrangement =
// adaptive): at rest it stays at rest; in shear its D_xy follows the
// uniform Q1 grid of the same finest spacing, it keeps its volume and shape
// across the re-meshes, and two ranks give the serial run's numbers; in
// Stokes flow its walls' reaction equals the particle stress.
#include <capsule/fluid/adaptive/adaptive_fluid_solver.h>
#include <capsule/fluid/lattice/lattice_fluid_solver.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "adaptive_shear_case.h"
#include "rheology_run.h"

using namespace Capsule;

namespace
{
  Capsule::RunParameters
  shear_case(const bool adaptive)
  {
    return CapsuleTest::adaptive_shear_case(adaptive, "adaptive_capsule");
  }

  struct History
  {
    std::vector<double>       deformation, volume;
    std::vector<unsigned int> remeshes;
  };

  /** D_xy, V/V0 and the re-meshes so far after each of @p n_steps. */
  History
  run(const RunParameters &p, const unsigned int n_steps, MPI_Comm comm)
  {
    FrontTrackingSimulation simulation(p, comm);
    const auto             *adaptive =
      dynamic_cast<const AdaptiveFluidSolver *>(&simulation.fluid());
    History h;
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        simulation.step();
        const auto s = simulation.sample();
        h.deformation.push_back(s.taylor_deformation);
        h.volume.push_back(s.volume_ratio);
        h.remeshes.push_back(adaptive != nullptr ? adaptive->n_remeshes() : 0);
      }
    return h;
  }
} // namespace

TEST(AdaptiveCapsule, CapsuleAtRestStaysAtRest)
{
  RunParameters p             = shear_case(true);
  p.fluid.imposed_flow        = "periodic box";
  p.fluid.periodic_directions = "x, y, z";
  FrontTrackingSimulation simulation(p);
  const Eigen::Matrix3Xd  start = simulation.membrane().current_positions;
  for (unsigned int n = 0; n < 20; ++n)
    simulation.step();
  const auto &fluid =
    dynamic_cast<const AdaptiveFluidSolver &>(simulation.fluid());
  double speed = 0;
  for (const auto &u : fluid.stepper().velocity_field())
    speed = std::max(speed, u.linfty_norm());
  EXPECT_LT(speed, 1e-12);
  EXPECT_LT(
    (simulation.membrane().current_positions - start).cwiseAbs().maxCoeff(),
    1e-12);
}

TEST(AdaptiveCapsule, ShearFollowsTheUniformGridAcrossReMeshes)
{
  const unsigned int n_steps  = 200; // gamma_dot t = 0.8
  const History      adaptive = run(shear_case(true), n_steps, MPI_COMM_WORLD);
  const History      uniform  = run(shear_case(false), n_steps, MPI_COMM_WORLD);
  const double       d_adaptive = adaptive.deformation.back(),
               d_uniform        = uniform.deformation.back();
  std::printf("D_xy at t = 0.8: adaptive %.6f, uniform %.6f (%+.2f%%); "
              "V/V0 - 1: %.2e, %.2e; %u re-meshes\n",
              d_adaptive,
              d_uniform,
              100. * (d_adaptive / d_uniform - 1.),
              adaptive.volume.back() - 1.,
              uniform.volume.back() - 1.,
              adaptive.remeshes.back());
  EXPECT_NEAR(d_adaptive, d_uniform, 0.02 * d_uniform);
  EXPECT_GE(adaptive.remeshes.back(), 2u);
  EXPECT_LT(std::abs(adaptive.volume.back() - 1.), 1e-3);

  // No jump at a re-mesh: the step after one changes D_xy and V like the
  // steps around it (their change per step varies smoothly).
  double worst_d = 0, worst_v = 0;
  for (unsigned int n = 2; n + 2 < n_steps; ++n)
    if (adaptive.remeshes[n - 1] != adaptive.remeshes[n - 2])
      {
        const auto change = [&](const std::vector<double> &x,
                                const unsigned int         k) {
          return x[k] - x[k - 1];
        };
        const double d_expected = 0.5 * (change(adaptive.deformation, n - 1) +
                                         change(adaptive.deformation, n + 1));
        worst_d =
          std::max(worst_d,
                   std::abs(change(adaptive.deformation, n) - d_expected) /
                     std::abs(d_expected));
        worst_v = std::max(worst_v,
                           std::abs(change(adaptive.volume, n) -
                                    0.5 * (change(adaptive.volume, n - 1) +
                                           change(adaptive.volume, n + 1))));
      }
  std::printf("at the re-meshes: D_xy's change per step off its neighbours' "
              "mean by %.2e of it, V/V0's by %.2e\n",
              worst_d,
              worst_v);
  EXPECT_LT(worst_d, 0.05);
  EXPECT_LT(worst_v, 1e-5);

  // Distributed over the ranks, the same run as on one.
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    {
      const History serial = run(shear_case(true), n_steps, MPI_COMM_SELF);
      EXPECT_NEAR(serial.deformation.back(), d_adaptive, 1e-9);
      EXPECT_NEAR(serial.volume.back(), adaptive.volume.back(), 1e-9);
      EXPECT_EQ(serial.remeshes.back(), adaptive.remeshes.back());
    }
}

TEST(AdaptiveCapsule, ParticleStressEqualsTheWallReaction)
{
  // The walls' consistent reaction balances the solve's momentum
  // equations tested with the interpolant of y: mu gamma_dot V minus
  // sum_i m_i f_i y_i, which a kernel with exact first moments (the cubic
  // B-spline) carries to -sum y F_x over the nodes, the particle stress's.
  // (The cosine kernel's first moment is off by up to 0.021 h: measured
  // 1% of the excess apart here, doc/suspension.md.)
  RunParameters p = shear_case(true);
  p.output_folder += "/rheology";
  p.fluid.flow_regime     = "Stokes";
  p.fluid.time_step       = 1e-2;
  p.fluid.end_time        = 0.5;
  p.front_tracking.kernel = "cubic B-spline";
  p.log_every             = 25;
  const auto v            = CapsuleTest::last_rheology_row(p);
  std::printf("adaptive, Stokes: relative viscosity %.10f (particle "
              "stress), %.10f (walls)\n",
              v[1],
              v[2]);
  // At least half of a rigid sphere's 5/2 phi.
  EXPECT_GT(v[1] - 1., 0.5 * 2.5 * 4. / 3. * M_PI / 256.);
  EXPECT_NEAR(v[2], v[1], 1e-6 * (v[1] - 1.));
}
