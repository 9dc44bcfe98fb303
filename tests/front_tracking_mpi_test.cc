// The coupled simulation under mpirun -np 2 equals the serial one to
// solver tolerance: a capsule in shear, 50 steps, with the distributed CG
// pressure, with the FFT pressure and on the staggered grid; three
// capsules, whose forces and nodes the two ranks split.
#include <capsule/membrane/membrane_partition.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/simulation/front_tracking_simulation.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "scratch_folder.h"

using namespace Capsule;

TEST(FrontTrackingMpi, ParallelEqualsSerial)
{
  for (const auto &[solver, arrangement] :
       std::vector<std::pair<std::string, std::string>>{
         {"finite difference", "collocated"},
         {"finite difference FFT", "collocated"},
         {"finite difference FFT", "staggered"}})
    {
      RunParameters p;
      p.output_folder = CapsuleTest::scratch_folder("front_tracking_mpi");
      p.membrane.icosphere_level  = 3;
      p.membrane.capillary_number = 0.1;
      p.fluid.n_cells             = {{32, 32, 16}};
      p.fluid.time_step           = 2e-3;
      p.fluid.pressure_solver     = solver;
      p.fluid.grid_arrangement    = arrangement;
      p.fluid.pressure_tolerance  = 1e-12;
      FrontTrackingSimulation parallel(p, MPI_COMM_WORLD);
      FrontTrackingSimulation serial(p, MPI_COMM_SELF);
      for (unsigned int n = 0; n < 50; ++n)
        {
          parallel.step();
          serial.step();
        }
      const Eigen::Matrix3Xd moved = serial.membrane().current_positions -
                                     serial.membrane().reference_positions();
      EXPECT_GT(moved.cwiseAbs().maxCoeff(), 1e-3)
        << solver << ", " << arrangement;
      EXPECT_LT((parallel.membrane().current_positions -
                 serial.membrane().current_positions)
                  .cwiseAbs()
                  .maxCoeff(),
                1e-9 * moved.cwiseAbs().maxCoeff())
        << solver << ", " << arrangement;
    }
}

TEST(FrontTrackingMpi, ThreeCapsulesParallelEqualsSerial)
{
  RunParameters p;
  p.output_folder = CapsuleTest::scratch_folder("front_tracking_mpi_three");
  p.membrane.icosphere_level    = 3;
  p.membrane.capillary_number   = 0.1;
  p.fluid.n_cells               = {{32, 32, 16}};
  p.fluid.time_step             = 2e-3;
  p.fluid.pressure_solver       = "finite difference FFT";
  p.fluid.grid_arrangement      = "staggered";
  p.capsules.number_of_capsules = 3;
  p.capsules.placement_seed     = 4;
  FrontTrackingSimulation parallel(p, MPI_COMM_WORLD);
  FrontTrackingSimulation serial(p, MPI_COMM_SELF);
  ASSERT_EQ(serial.membrane().n_components(), 3u);
  for (unsigned int n = 0; n < 50; ++n)
    {
      parallel.step();
      serial.step();
    }
  const Eigen::Matrix3Xd moved = serial.membrane().current_positions -
                                 serial.membrane().reference_positions();
  EXPECT_GT(moved.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((parallel.membrane().current_positions -
             serial.membrane().current_positions)
              .cwiseAbs()
              .maxCoeff(),
            1e-9 * moved.cwiseAbs().maxCoeff());
}

TEST(FrontTrackingMpi, CapsulesAreSplitBetweenTheRanks)
{
  // Five capsules of unequal size (radius scales the mesh, not its node
  // count: 642 nodes each), split in contiguous blocks.
  MembraneParameters            m;
  std::vector<CapsulePlacement> placements(5);
  for (unsigned int k = 0; k < 5; ++k)
    placements[k].center = {{3. * k, 0., 0.}};
  const ShellMesh         mesh = ShellMeshFactory::create(m, placements);
  const MembranePartition partition(mesh, MPI_COMM_WORLD);
  const unsigned int      rank =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  ASSERT_EQ(n_ranks, 2u);
  const auto [first, last]          = partition.owned_capsules();
  const auto [node_begin, node_end] = partition.owned_nodes();
  const auto [tri_begin, tri_end]   = partition.owned_triangles();
  // Rank 0 takes the first capsules, rank 1 the rest; 2 and 3 of five.
  EXPECT_EQ(first, rank == 0 ? 0u : 2u);
  EXPECT_EQ(last, rank == 0 ? 2u : 5u);
  EXPECT_EQ(node_begin, mesh.component_nodes(first).first);
  EXPECT_EQ(node_end, mesh.component_nodes(last - 1).second);
  EXPECT_EQ(tri_begin, mesh.component_triangles(first).first);
  EXPECT_EQ(tri_end, mesh.component_triangles(last - 1).second);
  // share(): every rank's columns reach every rank.
  Eigen::Matrix3Xd nodal =
    Eigen::Matrix3Xd::Constant(3, mesh.n_nodes(), std::nan(""));
  for (unsigned int i = node_begin; i < node_end; ++i)
    nodal.col(i) = Eigen::Vector3d(i, -double(i), 0.5 * i);
  partition.share(nodal);
  for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
    ASSERT_EQ((nodal.col(i) - Eigen::Vector3d(i, -double(i), 0.5 * i)).norm(),
              0.)
      << "node " << i;
  // One capsule on two ranks: one owns it, the other nothing.
  const ShellMesh single = ShellMeshFactory::create(m, {CapsulePlacement()});
  const MembranePartition one(single, MPI_COMM_WORLD);
  const auto              nodes = one.owned_nodes();
  EXPECT_EQ(nodes.second - nodes.first, rank == 1 ? single.n_nodes() : 0u);
  Eigen::Matrix3Xd whole =
    Eigen::Matrix3Xd::Constant(3, single.n_nodes(), rank == 1 ? 2. : -1.);
  one.share(whole);
  EXPECT_EQ((whole.array() - 2.).abs().maxCoeff(), 0.);
}
