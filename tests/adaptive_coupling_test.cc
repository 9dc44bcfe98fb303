// Spreading and interpolation on the finest level of the adaptive mesh
// (AdaptiveCoupling), for every kernel of support 2: the spread force
// density integrates to the total nodal force, spreading and
// interpolation are adjoint, a uniform flow is interpolated exactly, and a
// node whose stencil left the refined band is named. Serial and
// mpirun -np 2 (where each DoF is spread into and read by its owner).
#include <capsule/fluid/adaptive/adaptive_coupling.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_helpers.h"

using namespace Capsule;

TEST(AdaptiveCoupling, ConservesForceIsAdjointAndKeepsUniformFlow)
{
  AdaptiveGrid grid(MPI_COMM_WORLD,
                    {{10., 10., 5.}},
                    {{8, 8, 4}},
                    {{true, false, true}},
                    3,
                    2,
                    2);
  // Across the periodic end in x.
  const Eigen::Matrix3Xd x =
    CapsuleTest::sphere_points(642, 1., Eigen::Vector3d(4.6, -0.2, 0.1));
  grid.adapt(x);
  std::mt19937                           random(7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  Eigen::Matrix3Xd                       forces(3, x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (unsigned int c = 0; c < 3; ++c)
      forces(c, j) = uniform(random);
  const double volume =
    grid.finest_spacing(0) * grid.finest_spacing(1) * grid.finest_spacing(2);

  for (const KernelType type : {KernelType::cosine,
                                KernelType::peskin_4_point,
                                KernelType::cubic_b_spline})
    {
      const auto       kernel = Kernel::create(type);
      AdaptiveCoupling coupling(grid, *kernel);
      coupling.update(x);

      std::array<AdaptiveCoupling::Vector, 3> density, u, uniform_flow;
      for (unsigned int c = 0; c < 3; ++c)
        {
          density[c].reinit(grid.locally_owned_dofs(), MPI_COMM_WORLD);
          u[c].reinit(grid.locally_owned_dofs(), MPI_COMM_WORLD);
          uniform_flow[c].reinit(grid.locally_owned_dofs(), MPI_COMM_WORLD);
          uniform_flow[c] = 1. + c;
        }
      coupling.spread(forces, density);
      // A smooth field on the DoFs for the adjointness.
      for (const auto &cell : grid.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            {
              const auto dof = cell->vertex_dof_index(v, 0);
              if (grid.locally_owned_dofs().is_element(dof))
                for (unsigned int c = 0; c < 3; ++c)
                  u[c][dof] = std::sin(cell->vertex(v)[0] + c) *
                              std::cos(0.3 * cell->vertex(v)[1] * (c + 1));
            }
      for (auto &v : u)
        v.compress(dealii::VectorOperation::insert);

      Eigen::Vector3d total     = Eigen::Vector3d::Zero();
      double          grid_work = 0;
      for (unsigned int c = 0; c < 3; ++c)
        for (const auto dof : grid.locally_owned_dofs())
          {
            total[c] += density[c][dof] * volume;
            grid_work += density[c][dof] * u[c][dof] * volume;
          }
      for (unsigned int c = 0; c < 3; ++c)
        total[c] = dealii::Utilities::MPI::sum(total[c], MPI_COMM_WORLD);
      grid_work = dealii::Utilities::MPI::sum(grid_work, MPI_COMM_WORLD);
      const Eigen::Vector3d expected = forces.rowwise().sum();
      EXPECT_LT((total - expected).norm(), 1e-11 * forces.norm())
        << Option<KernelType>(type).name();

      Eigen::Matrix3Xd velocities;
      coupling.interpolate(u, velocities);
      const double node_work = (forces.array() * velocities.array()).sum();
      EXPECT_NEAR(grid_work, node_work, 1e-11 * std::abs(node_work))
        << Option<KernelType>(type).name();

      coupling.interpolate(uniform_flow, velocities);
      for (Eigen::Index j = 0; j < x.cols(); ++j)
        for (unsigned int c = 0; c < 3; ++c)
          ASSERT_NEAR(velocities(c, j), 1. + c, 1e-13)
            << Option<KernelType>(type).name() << ", node " << j;
    }

  // Moved by three margins without a re-mesh: a stencil leaves the band.
  const auto       kernel = Kernel::create(KernelType::cosine);
  AdaptiveCoupling coupling(grid, *kernel);
  Eigen::Matrix3Xd moved = x;
  moved.row(1).array() += 6. * grid.finest_spacing(1);
  EXPECT_THROW(coupling.update(moved), std::runtime_error);
}
