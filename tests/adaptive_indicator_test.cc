// The indicator function on the adaptive mesh (AdaptiveIndicator): for a
// static sphere 1 inside and 0 outside away from the interface, and its
// integral is the enclosed volume, serial and mpirun -np 2 alike; a capsule
// with lambda = 5 in shear follows the uniform Q1 grid of the same finest
// spacing, whose indicator is the lattice's.
#include <capsule/coupling/kernel.h>
#include <capsule/fluid/adaptive/adaptive_indicator.h>
#include <capsule/fluid/adaptive/adaptive_node_coupling.h>
#include <capsule/fluid/finite_element_pressure.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "adaptive_shear_case.h"

using namespace Capsule;

namespace
{
  /** The adaptive tests' shear case with lambda = 5. */
  RunParameters
  shear_case(const bool adaptive)
  {
    RunParameters p =
      CapsuleTest::adaptive_shear_case(adaptive, "adaptive_indicator");
    p.front_tracking.viscosity_ratio = 5.;
    // mu(I) every fifth step on both grids (a node moves less than 0.02 h
    // per step), which keeps the runs short.
    p.front_tracking.indicator_interval = 5;
    return p;
  }
} // namespace

namespace
{
  struct SphereIndicator
  {
    double h, integral, worst_inside, worst_outside;
  };

  /** I of a sphere of radius 1 (2562 nodes) at the centre of a box of 5,
   * finest h = 5/32 (the lattice test's), on the ranks of @p comm. */
  SphereIndicator
  sphere_indicator(MPI_Comm comm)
  {
    RunParameters p      = shear_case(true);
    p.fluid.extent       = {{5., 5., 5.}};
    p.fluid.n_cells      = {{4, 4, 4}};
    p.fluid.finest_level = 3;
    AdaptiveFluidSolver fluid(comm, p.fluid, 2);
    const ShellMesh     mesh = ShellMeshFactory::icosphere(4, 1.);
    fluid.refine(mesh.current_positions);
    const auto           kernel = Kernel::create("cosine");
    AdaptiveNodeCoupling coupling(fluid, *kernel);
    coupling.update(mesh.current_positions, true);
    AdaptiveIndicator indicator(fluid);
    const auto       &I = indicator.compute(mesh, coupling.weights());

    const double h           = fluid.grid().finest_spacing(0);
    const auto &inverse_mass = fluid.pressure_operators().inverse_lumped_mass();
    double      integral = 0, inside = 0, outside = 0;
    std::vector<bool> seen(fluid.grid().dof_handler().n_dofs(), false);
    for (const auto &cell : fluid.grid().dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto dof = cell->vertex_dof_index(v, 0);
            if (!I.in_local_range(dof) || seen[dof])
              continue;
            seen[dof]      = true;
            const double r = cell->vertex(v).norm();
            // Constrained DoFs have no mass of their own.
            if (inverse_mass[dof] > 0)
              integral += I[dof] / inverse_mass[dof];
            if (r < 1. - 2.5 * h)
              inside = std::max(inside, std::abs(I[dof] - 1.));
            if (r > 1. + 2.5 * h)
              outside = std::max(outside, std::abs(I[dof]));
          }
    const double volume = ShapeDiagnostics(mesh, mesh.current_positions).volume;
    return {h,
            dealii::Utilities::MPI::sum(integral, comm) / volume,
            dealii::Utilities::MPI::max(inside, comm),
            dealii::Utilities::MPI::max(outside, comm)};
  }
} // namespace

TEST(AdaptiveIndicator, StaticSphere)
{
  const SphereIndicator s = sphere_indicator(MPI_COMM_WORLD);
  std::printf("adaptive indicator (h %.4f): inside %.2e, outside %.2e, "
              "integral / volume %.6f\n",
              s.h,
              s.worst_inside,
              s.worst_outside,
              s.integral);
  // The lattice indicator's thresholds (indicator_function_test.cc).
  EXPECT_LT(s.worst_inside, 0.02);
  EXPECT_LT(s.worst_outside, 0.02);
  EXPECT_NEAR(s.integral, 1., 0.01);
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    {
      const SphereIndicator serial = sphere_indicator(MPI_COMM_SELF);
      EXPECT_NEAR(serial.integral, s.integral, 1e-9);
      EXPECT_NEAR(serial.worst_inside, s.worst_inside, 1e-9);
    }
}

TEST(AdaptiveIndicator, ViscosityContrastActsAsOnTheUniformGrid)
{
  // D_xy at gamma_dot t = 0.8 for lambda = 1 and 5 on both grids. The grids
  // differ by an offset that does not depend on lambda (+0.0027 on the
  // adaptive mesh for both: the coarse far field), so the contrast's
  // effect D(1) - D(5), which the indicator and mu(I) make, is compared.
  const unsigned int n_steps = 200;
  double             d[2][2], v[2];
  for (const bool adaptive : {true, false})
    for (const bool contrast : {true, false})
      {
        RunParameters p = shear_case(adaptive);
        if (!contrast)
          p.front_tracking.viscosity_ratio = 1.;
        FrontTrackingSimulation simulation(p);
        for (unsigned int n = 0; n < n_steps; ++n)
          simulation.step();
        const auto s          = simulation.sample();
        d[adaptive][contrast] = s.taylor_deformation;
        if (contrast)
          v[adaptive] = s.volume_ratio;
      }
  const double effect_adaptive = d[1][0] - d[1][1],
               effect_uniform  = d[0][0] - d[0][1];
  std::printf("D_xy at t = 0.8, lambda = 1 and 5: adaptive %.6f, %.6f; "
              "uniform %.6f, %.6f; the effect %.6f against %.6f (%+.2f%%); "
              "V/V0 - 1 at lambda = 5: %.2e, %.2e\n",
              d[1][0],
              d[1][1],
              d[0][0],
              d[0][1],
              effect_adaptive,
              effect_uniform,
              100. * (effect_adaptive / effect_uniform - 1.),
              v[1] - 1.,
              v[0] - 1.);
  EXPECT_GT(effect_uniform, 0.05); // a viscous capsule deforms less
  EXPECT_NEAR(effect_adaptive, effect_uniform, 0.02 * effect_uniform);
  // The offset is 1.8% of the smaller deformation at lambda = 5.
  EXPECT_NEAR(d[1][1], d[0][1], 0.025 * d[0][1]);
  EXPECT_LT(std::abs(v[1] - 1.), 1e-3);
}
