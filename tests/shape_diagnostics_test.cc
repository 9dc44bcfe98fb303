// Shape measures: second-order convergence of icosphere area and volume, and
// exact recovery of a known rotated ellipsoid; the largest principal
// curvature on a sphere and an ellipsoid.
#include <capsule/membrane/membrane_parameters.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/membrane/surface_curvature.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

using namespace Capsule;

TEST(ShapeDiagnostics, IcosphereAreaAndVolumeConvergeAtSecondOrder)
{
  const double        R = 1.3;
  std::vector<double> area_error, volume_error;
  for (unsigned int level = 2; level <= 5; ++level)
    {
      const ShellMesh        mesh = ShellMeshFactory::icosphere(level, R);
      const ShapeDiagnostics shape(mesh, mesh.reference_positions());
      area_error.push_back(std::abs(shape.area / (4 * M_PI * R * R) - 1.));
      volume_error.push_back(
        std::abs(shape.volume / (4. / 3. * M_PI * R * R * R) - 1.));
      EXPECT_LT(shape.centroid.norm(), 1e-13);
    }
  // Each level halves the edge length: the error ratio is 2^order.
  for (unsigned int k = 0; k + 1 < area_error.size(); ++k)
    {
      EXPECT_NEAR(std::log2(area_error[k] / area_error[k + 1]), 2., 0.1);
      EXPECT_NEAR(std::log2(volume_error[k] / volume_error[k + 1]), 2., 0.1);
    }
}

TEST(ShapeDiagnostics, RecoversRotatedEllipsoid)
{
  const double          a = 1.6, b = 0.7, c = 0.9, angle = 0.3;
  const ShellMesh       mesh = ShellMeshFactory::icosphere(5, 1.);
  const Eigen::Matrix3d Q =
    Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d  shift(0.4, -0.2, 0.1);
  const Eigen::Matrix3Xd x =
    (Q * Eigen::Vector3d(a, b, c).asDiagonal() * mesh.reference_positions())
      .colwise() +
    shift;
  const ShapeDiagnostics shape(mesh, x);
  EXPECT_NEAR(shape.L, a, 1e-3);
  EXPECT_NEAR(shape.B, b, 1e-3);
  EXPECT_NEAR(shape.W, c, 1e-3);
  EXPECT_NEAR(shape.taylor_deformation(), (a - b) / (a + b), 1e-3);
  // The shear-plane section of the inscribed polyhedron: same measure.
  EXPECT_NEAR(shape.profile_deformation, (a - b) / (a + b), 2e-3);
  EXPECT_NEAR(shape.theta, angle, 1e-3);
  EXPECT_NEAR(shape.volume, 4. / 3. * M_PI * a * b * c, 1e-3 * shape.volume);
  EXPECT_LT((shape.centroid - shift).norm(), 1e-12);
  // Inertia tensor of the solid ellipsoid, unit density: V/5 (b^2 + c^2) etc.
  const double    V = shape.volume;
  Eigen::Matrix3d I =
    Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal();
  I = V / 5. * Q * I * Q.transpose();
  EXPECT_LT((shape.inertia - I).norm(), 2e-3 * I.norm());
  // Eq. 24 is accurate to 1.061% for any ellipsoid.
  EXPECT_NEAR(shape.ellipsoid_area_estimate() / shape.area, 1., 0.0107);
}

// The icosphere has icosahedral symmetry, so its second-moment tensor is
// isotropic, and second moments transform exactly under a linear map: the
// inertia-tensor D_xy of a linearly deformed icosphere is the ellipsoid's to
// round-off at any level, even for the small D of the small-deformation
// limit. The measure cannot bias D_xy / epsilon.
TEST(ShapeDiagnostics, InertiaMeasureExactForLinearMapsOfIcosphere)
{
  for (const unsigned int level : {2u, 4u})
    {
      const ShellMesh mesh = ShellMeshFactory::icosphere(level, 1.);
      for (const double delta : {0.002, 0.02, 0.2})
        {
          const double          a = 1. + delta, b = 1. / (1. + delta);
          const Eigen::Matrix3d Q =
            Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
          const Eigen::Matrix3Xd x = Q *
                                     Eigen::Vector3d(a, b, 1.).asDiagonal() *
                                     mesh.reference_positions();
          const ShapeDiagnostics shape(mesh, x);
          EXPECT_NEAR(shape.taylor_deformation() / ((a - b) / (a + b)),
                      1.,
                      1e-10);
          EXPECT_NEAR(shape.theta, 0.7, 1e-10);
        }
    }
}

TEST(ShapeDiagnostics, InclinationRangeAndNegativeAngles)
{
  const ShellMesh mesh = ShellMeshFactory::icosphere(4, 1.);
  for (const double angle : {-1.2, -0.4, 0.9, 1.5})
    {
      const Eigen::Matrix3d Q =
        Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3Xd x = Q *
                                 Eigen::Vector3d(1.4, 0.8, 1.).asDiagonal() *
                                 mesh.reference_positions();
      const ShapeDiagnostics shape(mesh, x);
      EXPECT_NEAR(shape.theta, angle, 2e-3);
      EXPECT_GT(shape.theta, -M_PI / 2);
      EXPECT_LE(shape.theta, M_PI / 2);
    }
}

TEST(ShapeDiagnostics, SeveralCapsulesMustBeNamed)
{
  // Without a capsule number a suspension's mesh is refused rather than
  // silently measured as its first capsule.
  MembraneParameters m;
  m.icosphere_level = 2;
  std::vector<CapsulePlacement> placements(2);
  placements[1].center = {{3., 0., 0.}};
  const ShellMesh mesh = ShellMeshFactory::create(m, placements);
  EXPECT_THROW(ShapeDiagnostics(mesh, mesh.reference_positions()),
               std::logic_error);
  EXPECT_NEAR(ShapeDiagnostics(mesh, mesh.reference_positions(), 1).centroid[0],
              3.,
              1e-12);
}

// The largest principal curvature from the first-ring quadric fits: on the
// icosphere's nodes (on the sphere) it converges to 1/R at second order in
// the edge; on an ellipsoid with semi-axes a > c > b, drawn out like a capsule
// in planar extension, it is the tips' a / b^2, at second order too (the
// mapped icosphere's edges are stretched by a / b at the tips, and the
// nearest node to the tip lies within an edge of it).
TEST(SurfaceCurvature, SphereConvergesAtSecondOrder)
{
  const double        R = 1.3;
  std::vector<double> error;
  for (unsigned int level = 2; level <= 5; ++level)
    {
      const ShellMesh mesh = ShellMeshFactory::icosphere(level, R);
      error.push_back(std::abs(
        SurfaceCurvature(mesh).largest(mesh.reference_positions()) * R - 1.));
    }
  for (unsigned int k = 0; k + 1 < error.size(); ++k)
    std::printf("sphere level %u: |kappa R - 1| %.3e, order %.2f\n",
                k + 2,
                error[k],
                std::log2(error[k] / error[k + 1]));
  EXPECT_NEAR(std::log2(error[2] / error[3]), 2., 0.3);
  EXPECT_LT(error[3], 1e-3);
}

TEST(SurfaceCurvature, EllipsoidTipsConverge)
{
  const double        a = 1.6, b = 0.55, c = 1.15, exact = a / (b * b);
  std::vector<double> error;
  for (unsigned int level = 3; level <= 6; ++level)
    {
      const ShellMesh        mesh = ShellMeshFactory::icosphere(level, 1.);
      const Eigen::Matrix3Xd x =
        Eigen::Vector3d(a, b, c).asDiagonal() * mesh.reference_positions();
      error.push_back(std::abs(SurfaceCurvature(mesh).largest(x) / exact - 1.));
    }
  for (unsigned int k = 0; k < error.size(); ++k)
    std::printf("ellipsoid level %u: |kappa / (a/b^2) - 1| %.3e\n",
                k + 3,
                error[k]);
  EXPECT_NEAR(std::log2(error[2] / error[3]), 2., 0.3);
  EXPECT_LT(error[3], 5e-4);
}
