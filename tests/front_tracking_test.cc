// The coupled simulation: a capsule in fluid at rest stays at rest, and a
// capsule carried by a uniform stream across the periodic box neither
// deforms nor loses volume.
#include <capsule/base/checkpoint.h>
#include <capsule/fluid/lattice/projection_stepper.h>
#include <capsule/fluid/staggered/staggered_stepper.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "rheology_run.h"
#include "scratch_folder.h"

using namespace Capsule;

namespace
{
  RunParameters
  small_case(const std::string &flow)
  {
    RunParameters p;
    p.output_folder             = CapsuleTest::scratch_folder("front_tracking");
    p.membrane.icosphere_level  = 3;
    p.membrane.capillary_number = 0.1;
    p.fluid.imposed_flow        = flow;
    p.fluid.extent              = {{5., 5., 5.}};
    p.fluid.n_cells             = {{16, 16, 16}};
    p.fluid.time_step           = 5e-3;
    p.fluid.pressure_solver     = "finite difference FFT";
    return p;
  }
} // namespace

TEST(FrontTracking, CapsuleAtRestStaysAtRest)
{
  for (const std::string arrangement : {"collocated", "staggered"})
    {
      RunParameters p          = small_case("channel");
      p.fluid.grid_arrangement = arrangement;
      FrontTrackingSimulation simulation(p);
      for (unsigned int n = 0; n < 50; ++n)
        simulation.step();
      double speed = 0;
      for (const auto &component :
           dynamic_cast<LatticeFluidSolver &>(simulation.fluid())
             .velocity_field())
        for (const double u : component)
          speed = std::max(speed, std::abs(u));
      EXPECT_LT(speed, 1e-10) << arrangement;
      EXPECT_LT((simulation.membrane().current_positions -
                 simulation.membrane().reference_positions())
                  .cwiseAbs()
                  .maxCoeff(),
                1e-10)
        << arrangement;
    }
}

TEST(FrontTracking, UniformStreamCarriesTheCapsuleUndeformed)
{
  // Periodic box of length 5 moving at u = 1 along x: one transit is t = 5.
  for (const std::string arrangement : {"collocated", "staggered"})
    {
      RunParameters p          = small_case("periodic box");
      p.fluid.time_step        = 0.02;
      p.fluid.grid_arrangement = arrangement;
      FrontTrackingSimulation simulation(p);
      dynamic_cast<LatticeFluidSolver &>(simulation.fluid())
        .set_velocity([](const std::array<double, 3> &) {
          return std::array<double, 3>{{1., 0., 0.}};
        });
      const auto start = simulation.sample();
      while (simulation.fluid().time() < 5. - 1e-9)
        simulation.step();
      const auto end = simulation.sample();
      EXPECT_LT(end.taylor_deformation, 1e-3) << arrangement;
      EXPECT_NEAR(end.volume_ratio, 1., 1e-3) << arrangement;
      // The centroid moved one box length (the mesh is not wrapped).
      EXPECT_NEAR(end.centroid[0] - start.centroid[0], 5., 1e-6) << arrangement;
      EXPECT_NEAR(end.centroid[1], start.centroid[1], 1e-9) << arrangement;
    }
}

TEST(FrontTracking, ViscousInteriorDeformsLess)
{
  // lambda = 5 against lambda = 1, same capsule and flow, t = 1: a more
  // viscous interior resists the shear (paper Fig. 6a: smaller D_xy).
  std::vector<double> deformation;
  for (const double lambda : {1., 5.})
    {
      RunParameters p                  = small_case("simple shear");
      p.fluid.extent                   = {{10., 10., 5.}};
      p.fluid.n_cells                  = {{32, 32, 16}};
      p.fluid.time_step                = 2e-3;
      p.front_tracking.viscosity_ratio = lambda;
      FrontTrackingSimulation simulation(p);
      while (simulation.fluid().time() < 1. - 1e-9)
        simulation.step();
      deformation.push_back(simulation.sample().taylor_deformation);
      if (lambda != 1.)
        {
          // The viscosity field: lambda mu_c at the centre, mu_c far away.
          const auto &fluid =
            dynamic_cast<LatticeFluidSolver &>(simulation.fluid());
          const auto &l  = fluid.layout();
          const auto &mu = fluid.output_fields().viscosity;
          EXPECT_NEAR(mu[l.index(16, 16, 8)], lambda, 0.05 * lambda);
          EXPECT_NEAR(mu[l.index(0, 16, 0)], 1., 1e-12);
        }
    }
  std::cout << "D_xy at t = 1: " << deformation[0] << " (lambda 1), "
            << deformation[1] << " (lambda 5)" << std::endl;
  EXPECT_LT(deformation[1], 0.8 * deformation[0]);
}

TEST(FrontTracking, DenseInteriorIsCarriedWithTheCapsule)
{
  // Density ratio 3 in a uniform stream: the density field follows the
  // capsule (3 rho_c at its centre after it moved, rho_c far away) and the
  // capsule still travels undeformed.
  RunParameters p                = small_case("periodic box");
  p.front_tracking.density_ratio = 3.;
  FrontTrackingSimulation simulation(p);
  auto &fluid = dynamic_cast<LatticeFluidSolver &>(simulation.fluid());
  fluid.set_velocity([](const std::array<double, 3> &) {
    return std::array<double, 3>{{1., 0., 0.}};
  });
  while (fluid.time() < 1. - 1e-9)
    simulation.step();
  const auto  end = simulation.sample();
  const auto &l   = fluid.layout();
  // The centre moved from x = 0 to x = 1.
  const auto centre = [&](const double x) {
    const double h = l.spacing(0);
    return l.index(static_cast<unsigned int>(
                     std::lround((x - fluid.grid().lower_corner()[0]) / h)),
                   l.n_points(1) / 2,
                   l.n_points(2) / 2);
  };
  EXPECT_NEAR(end.centroid[0], 1., 1e-6);
  const auto &density = fluid.output_fields().density;
  EXPECT_NEAR(density[centre(1.)],
              3. * p.fluid.density(),
              0.05 * p.fluid.density());
  EXPECT_NEAR(density[l.index(0, 0, 0)], p.fluid.density(), 1e-12);
  EXPECT_LT(end.taylor_deformation, 1e-3);
  EXPECT_NEAR(end.volume_ratio, 1., 1e-3);
}

TEST(FrontTracking, UnstableRunStopsAndCheckpointsTheLastGoodStep)
{
  // A membrane far too stiff for the time step explodes within a few
  // steps, out of the box. The start-up check bounds the step by the
  // small-strain area modulus, 11 mu Delta / K = 0.0164 here (Skalak C = 10,
  // Ca 0.1, Stokes flow, where that bound was measured); prestretched by 2
  // the strain-hardening membrane is about 100 times stiffer, which no
  // start-up check sees (measured: stopped at step 4; without the
  // prestretch the run is stable). The run must stop with a message naming
  // the step, report failure, and leave a readable checkpoint of the last
  // completed step.
  RunParameters p                        = small_case("simple shear");
  p.output_folder                        = p.output_folder + "/unstable";
  p.membrane.law                         = "skalak";
  p.membrane.skalak_c                    = 10.;
  p.membrane.prestretch                  = 2.;
  p.fluid.flow_regime                    = "Stokes";
  p.fluid.grid_arrangement               = "staggered";
  p.fluid.time_step                      = 1.5e-2;
  p.fluid.end_time                       = 1.;
  p.log_every                            = 1000;
  p.front_tracking.vtu_interval          = 0;
  p.front_tracking.fluid_output_interval = 0;
  std::filesystem::remove_all(p.output_folder);
  std::filesystem::create_directories(p.output_folder);
  FrontTrackingSimulation simulation(p);
  std::ostringstream      log;
  ASSERT_EQ(simulation.run(log), FrontTrackingSimulation::Outcome::failed)
    << log.str();
  EXPECT_NE(log.str().find("The run stopped at step"), std::string::npos)
    << log.str();
  const Checkpoint saved = Checkpoint::read(p.output_folder + "/checkpoint.h5");
  EXPECT_EQ(saved.get_scalar("run.steps"), simulation.n_steps());
  EXPECT_LT(simulation.n_steps(), 20u);
  const auto &x = saved.get("membrane.positions");
  EXPECT_TRUE(
    std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }));
}

TEST(FrontTracking, OneCapsuleInAListIsTheSingleCapsuleBitForBit)
{
  RunParameters single         = small_case("simple shear");
  single.fluid.extent          = {{8., 8., 4.}};
  single.fluid.n_cells         = {{32, 32, 16}};
  single.membrane.center       = {{0.3, -0.2, 0.1}};
  RunParameters listed         = single;
  listed.membrane.center       = {{0., 0., 0.}};
  listed.capsules.capsule_list = single.output_folder + "/one.csv";
  {
    std::ofstream csv(listed.capsules.capsule_list);
    csv << "x,y,z,radius\n0.3,-0.2,0.1,1\n";
  }
  FrontTrackingSimulation a(single), b(listed);
  for (unsigned int n = 0; n < 20; ++n)
    {
      a.step();
      b.step();
    }
  EXPECT_GT((a.membrane().current_positions -
             a.membrane().reference_positions())
              .cwiseAbs()
              .maxCoeff(),
            1e-3);
  EXPECT_TRUE(a.membrane().current_positions == b.membrane().current_positions);
  EXPECT_EQ(a.sample().taylor_deformation, b.sample().taylor_deformation);
}

TEST(FrontTracking, ACapsuleWithItsOwnLawInAListIsThatSingleCapsule)
{
  // The list's law and capillary number replace subsection Membrane's for
  // that capsule alone: a Skalak capsule at epsilon 0.15 listed under an
  // NH membrane at 0.3 is the single Skalak capsule at 0.15 bit for bit,
  // and differs from the same list without the two columns.
  RunParameters single             = small_case("simple shear");
  single.fluid.extent              = {{8., 8., 4.}};
  single.fluid.n_cells             = {{32, 32, 16}};
  single.membrane.law              = "skalak";
  single.membrane.skalak_c         = 2.;
  single.membrane.capillary_number = 0.15;
  RunParameters listed             = single;
  listed.membrane.law              = "neo-hookean";
  listed.membrane.capillary_number = 0.3;
  listed.capsules.capsule_list     = single.output_folder + "/own_law.csv";
  RunParameters plain              = listed;
  plain.capsules.capsule_list      = single.output_folder + "/plain.csv";
  {
    std::ofstream csv(listed.capsules.capsule_list);
    csv << "x,y,z,radius,law,capillary number\n0,0,0,1,skalak,0.15\n";
    std::ofstream plain_csv(plain.capsules.capsule_list);
    plain_csv << "x,y,z,radius\n0,0,0,1\n";
  }
  FrontTrackingSimulation a(single), b(listed), c(plain);
  for (unsigned int n = 0; n < 20; ++n)
    {
      a.step();
      b.step();
      c.step();
    }
  EXPECT_TRUE(a.membrane().current_positions == b.membrane().current_positions);
  EXPECT_EQ(a.sample().taylor_deformation, b.sample().taylor_deformation);
  EXPECT_GT((a.membrane().current_positions - c.membrane().current_positions)
              .cwiseAbs()
              .maxCoeff(),
            1e-4);
}

TEST(FrontTracking, TwoCapsulesInShearKeepThePointSymmetry)
{
  // Capsules at +-(-1.3, 0.3, 0), approaching: simple shear between walls
  // is symmetric under x -> -x about the box centre, and so are the
  // staggered grid and the icosphere, so the pair stays point symmetric
  // while it interacts: opposite centroids, equal deformations, both
  // volumes kept. The upper capsule moves to +x, the lower to -x.
  RunParameters p                 = small_case("simple shear");
  p.fluid.extent                  = {{8., 8., 4.}};
  p.fluid.n_cells                 = {{32, 32, 16}};
  p.fluid.flow_regime             = "Stokes";
  p.fluid.grid_arrangement        = "staggered";
  p.front_tracking.kernel         = "divergence-conforming B-spline";
  p.front_tracking.node_advection = "Adams-Bashforth 2";
  p.capsules.capsule_list         = p.output_folder + "/pair.csv";
  {
    std::ofstream csv(p.capsules.capsule_list);
    csv << "-1.3,0.3,0,1\n1.3,-0.3,0,1\n";
  }
  FrontTrackingSimulation simulation(p);
  ASSERT_EQ(simulation.membrane().n_components(), 2u);
  while (simulation.fluid().time() < 0.5 - 1e-9)
    simulation.step();
  const auto first = simulation.sample(0), second = simulation.sample(1);
  EXPECT_LT((first.centroid + second.centroid).norm(), 1e-9);
  EXPECT_NEAR(first.taylor_deformation, second.taylor_deformation, 1e-9);
  EXPECT_GT(first.taylor_deformation, 0.02);
  EXPECT_NEAR(first.volume_ratio, 1., 1e-3);
  EXPECT_NEAR(second.volume_ratio, 1., 1e-3);
  EXPECT_GT(first.centroid[0], -1.3 + 0.05);
  EXPECT_LT(second.centroid[0], 1.3 - 0.05);
}

namespace
{
  /** One capsule in Stokes shear between walls at ratio @p lambda on
   * @p cells cells of an 8 x 8 x 4 box, run to t = @p end: its last
   * rheology.csv row. */
  std::array<double, 5>
  capsule_rheology(const double                       lambda,
                   const std::array<unsigned int, 3> &cells,
                   const double                       end)
  {
    RunParameters p = small_case("simple shear");
    p.output_folder += "/rheology_" + std::to_string(cells[0]);
    p.fluid.extent                   = {{8., 8., 4.}};
    p.fluid.n_cells                  = cells;
    p.fluid.flow_regime              = "Stokes";
    p.fluid.grid_arrangement         = "staggered";
    p.fluid.end_time                 = end;
    p.front_tracking.kernel          = "divergence-conforming B-spline";
    p.front_tracking.node_advection  = "Adams-Bashforth 2";
    p.front_tracking.viscosity_ratio = lambda;
    p.log_every                      = 50;
    const auto v                     = CapsuleTest::last_rheology_row(p);
    std::cout << "lambda " << lambda << ", " << cells[0] << " cells: relative "
              << "viscosity " << std::setprecision(10) << v[1]
              << " (particle stress), " << v[2] << " (walls), N1 " << v[3]
              << ", N2 " << v[4] << std::endl;
    return v;
  }
} // namespace

TEST(FrontTracking, ParticleStressEqualsTheWallShearStress)
{
  // One capsule in Stokes shear between walls: the mean shear stress on
  // the walls is mu gamma_dot plus the particle stress -(1/V) sum y F_x,
  // by the x-momentum balance of each slab y = const, which the MAC
  // scheme keeps discretely and the kernels' first moments carry over to
  // the nodes: the two relative viscosities of rheology.csv agree to
  // round-off at lambda = 1.
  const auto v = capsule_rheology(1., {{32, 32, 16}}, 0.5);
  // The capsule raises the viscosity: at least half of a rigid sphere's
  // 5/2 phi.
  EXPECT_GT(v[1] - 1., 0.5 * 2.5 * 4. / 3. * M_PI / 256.);
  EXPECT_NEAR(v[2], v[1], 1e-9 * (v[1] - 1.));
}

TEST(FrontTracking, ParticleStressEqualsTheWallShearStressOnTheCollocatedGrid)
{
  // The collocated lattice has no Stokes solve: at Re 0.01 the two
  // measures differ by the slab's momentum, which decays with the box's
  // viscous time rho H^2 / mu = 0.64 (measured gap over the excess
  // -9.4e-4, -2.9e-4, -6.7e-5, -1.2e-5 at t = 1.25, 1.5, 1.75, 2, and
  // 3.3e-5 at t = 3, where the capsule still creeps; 3e-5 at t = 3 on 64
  // cells as well: inertia, not the spacing).
  RunParameters p = small_case("simple shear");
  p.output_folder += "/rheology_collocated";
  p.fluid.extent                  = {{8., 8., 4.}};
  p.fluid.n_cells                 = {{32, 32, 16}};
  p.fluid.reynolds_number         = 0.01;
  p.fluid.pressure_solver         = "finite difference";
  p.fluid.end_time                = 2.;
  p.front_tracking.kernel         = "cubic B-spline";
  p.front_tracking.node_advection = "Adams-Bashforth 2";
  p.log_every                     = 50;
  const auto v                    = CapsuleTest::last_rheology_row(p);
  std::cout << "collocated, Re 0.01: relative viscosity "
            << std::setprecision(10) << v[1] << " (particle stress), " << v[2]
            << " (walls)" << std::endl;
  EXPECT_GT(v[1] - 1., 0.5 * 2.5 * 4. / 3. * M_PI / 256.);
  EXPECT_NEAR(v[2], v[1], 2e-4 * (v[1] - 1.));
}

TEST(FrontTracking, ParticleStressWithAViscousInteriorConvergesToTheWalls)
{
  // With lambda = 5 the interior's extra stress enters the particle
  // stress through the sharp membrane, 2 mu (lambda - 1) oint u n dA, and
  // the walls through the grid's smeared viscosity field: the two agree
  // to the grid's accuracy, and closer on a finer grid.
  const auto   coarse     = capsule_rheology(5., {{32, 32, 16}}, 0.25);
  const auto   fine       = capsule_rheology(5., {{64, 64, 32}}, 0.25);
  const double gap_coarse = std::abs(coarse[2] - coarse[1]);
  const double gap_fine   = std::abs(fine[2] - fine[1]);
  EXPECT_LT(gap_coarse, 0.1 * (coarse[1] - 1.));
  EXPECT_LT(gap_fine, 0.6 * gap_coarse);
}
