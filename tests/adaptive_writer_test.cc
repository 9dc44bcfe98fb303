// The adaptive mesh's output: a PVTU record per output over one VTU per
// rank with u, v, w, pressure, and the refinement level and owning rank
// per cell, and a PVD collection of the outputs. Serial and
// mpirun -np 2.
#include <capsule/fluid/adaptive/adaptive_writer.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_folder.h"
#include "test_helpers.h"

using namespace Capsule;

namespace
{
  std::string
  text_of(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }
} // namespace

TEST(AdaptiveWriter, RecordsFieldsLevelsAndRanks)
{
  const std::string  folder = CapsuleTest::scratch_folder("adaptive_writer");
  const unsigned int ranks =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);

  FluidParameters p;
  p.extent          = {{10., 10., 5.}};
  p.reynolds_number = 1.;
  AdaptiveGrid grid(
    MPI_COMM_WORLD, p.extent, {{4, 4, 2}}, p.periodic(), 2, 2, 2);
  Eigen::Matrix3Xd x =
    CapsuleTest::sphere_points(300, 1., Eigen::Vector3d(-1., 0., 0.));
  grid.adapt(x);
  AdaptiveStepper fluid(grid, p);
  AdaptiveWriter  writer(folder, "fluid");
  EXPECT_EQ(writer.write(fluid, grid), "fluid_0000.pvtu");
  x.row(0).array() += 2.;
  fluid.refine(x);
  fluid.step();
  EXPECT_EQ(writer.write(fluid, grid), "fluid_0001.pvtu");
  MPI_Barrier(MPI_COMM_WORLD);

  const std::string record = text_of(folder + "/fluid_0001.pvtu");
  for (const std::string name :
       {"\"u\"", "\"w\"", "\"pressure\"", "\"level\"", "\"rank\""})
    EXPECT_NE(record.find(name), std::string::npos) << name;
  for (unsigned int r = 0; r < ranks; ++r)
    EXPECT_TRUE(std::filesystem::exists(folder + "/fluid_0001." +
                                        std::to_string(r) + ".vtu"))
      << r;
  const std::string collection = text_of(folder + "/fluid.pvd");
  EXPECT_NE(collection.find("fluid_0000.pvtu"), std::string::npos);
  EXPECT_NE(collection.find("fluid_0001.pvtu"), std::string::npos);
}
