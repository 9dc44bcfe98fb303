// Under MPI the membrane is replicated: every rank must hold the same mesh
// and compute bitwise the same forces and diagnostics, or spreading and
// interpolation would disagree between ranks.
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/neo_hookean_law.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include "test_helpers.h"

using namespace Capsule;

TEST(MembraneReplication, RanksAgreeBitwise)
{
  ASSERT_EQ(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 2u);
  const ShellMesh        mesh = ShellMeshFactory::icosphere(3, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.05);
  const NeoHookeanLaw       law(1.);
  Eigen::Matrix3Xd          f;
  const double              energy = ElasticForce(mesh, law).compute(x, f);
  const ShapeDiagnostics    shape(mesh, x);
  const std::vector<double> local = {
    energy, f.sum(), f.cwiseAbs().sum(), shape.volume, shape.L, shape.theta};
  for (const double v : local)
    {
      EXPECT_EQ(dealii::Utilities::MPI::min(v, MPI_COMM_WORLD),
                dealii::Utilities::MPI::max(v, MPI_COMM_WORLD));
      EXPECT_NE(v, 0.);
    }
}
