// Nodal forces of the constant-strain triangles: exact energy gradient,
// balance, frame invariance, closed-form single-triangle tensions, the
// Laplace pressure of an inflated sphere, and the force-area conventions.
#include <capsule/membrane/drop_law.h>
#include <capsule/membrane/elastic_force.h>
#include <capsule/membrane/neo_hookean_law.h>
#include <capsule/membrane/shell_mesh_factory.h>
#include <capsule/membrane/skalak_law.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "test_helpers.h"

using namespace Capsule;

namespace
{
  std::vector<std::unique_ptr<ConstitutiveLaw>>
  all_laws()
  {
    std::vector<std::unique_ptr<ConstitutiveLaw>> laws;
    laws.push_back(std::make_unique<NeoHookeanLaw>(1.));
    laws.push_back(std::make_unique<SkalakLaw>(1., 1.));
    laws.push_back(std::make_unique<SkalakLaw>(1., 10.));
    laws.push_back(std::make_unique<DropLaw>(1.));
    return laws;
  }
} // namespace

TEST(ElasticForce, ForcesAreTheNegativeEnergyGradient)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(2, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.05);
  for (const auto &law : all_laws())
    {
      const ElasticForce force(mesh, *law);
      Eigen::Matrix3Xd   f;
      force.compute(x, f);
      const Eigen::Matrix3Xd fd = CapsuleTest::negative_gradient_by_differences(
        [&](const Eigen::Matrix3Xd &y) { return force.energy(y); }, x);
      const double error =
        (f - fd).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff();
      EXPECT_LT(error, 1e-6) << law->name();
    }
}

TEST(ElasticForce, EnergyReturnedByComputeEqualsEnergy)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(2, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.05);
  const NeoHookeanLaw law(1.);
  const ElasticForce  force(mesh, law);
  Eigen::Matrix3Xd    f;
  EXPECT_NEAR(force.compute(x, f), force.energy(x), 1e-12 * force.energy(x));
  EXPECT_GT(force.energy(x), 0.);
}

TEST(ElasticForce, ReferenceConfigurationIsForceFree)
{
  const ShellMesh mesh = ShellMeshFactory::icosphere(3, 1.);
  for (const auto &law : all_laws())
    {
      if (law->name() == "drop")
        continue; // a drop is stressed in every shape
      const ElasticForce force(mesh, *law);
      Eigen::Matrix3Xd   f;
      force.compute(mesh.reference_positions(), f);
      EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-13) << law->name();
    }
}

TEST(ElasticForce, NoNetForceOrTorque)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(3, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.03);
  for (const auto &law : all_laws())
    {
      const ElasticForce force(mesh, *law);
      Eigen::Matrix3Xd   f;
      force.compute(x, f);
      const double    scale  = f.colwise().norm().sum();
      Eigen::Vector3d torque = Eigen::Vector3d::Zero();
      for (int i = 0; i < x.cols(); ++i)
        torque += x.col(i).cross(f.col(i));
      EXPECT_LT(f.rowwise().sum().norm(), 1e-13 * scale) << law->name();
      EXPECT_LT(torque.norm(), 1e-13 * scale) << law->name();
    }
}

TEST(ElasticForce, FrameInvariance)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(2, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.05);
  const Eigen::Matrix3d  Q = CapsuleTest::rotation();
  const Eigen::Matrix3Xd y = (Q * x).colwise() + Eigen::Vector3d(3., -1., 2.);
  for (const auto &law : all_laws())
    {
      const ElasticForce force(mesh, *law);
      Eigen::Matrix3Xd   f_x, f_y;
      const double       e_x = force.compute(x, f_x);
      const double       e_y = force.compute(y, f_y);
      EXPECT_NEAR(e_x, e_y, 1e-12 * e_x);
      EXPECT_LT((Q * f_x - f_y).cwiseAbs().maxCoeff(),
                1e-12 * f_x.cwiseAbs().maxCoeff())
        << law->name();
      std::vector<ElasticForce::ElementState> s_x, s_y;
      force.element_states(x, s_x);
      force.element_states(y, s_y);
      for (unsigned int e = 0; e < s_x.size(); ++e)
        {
          EXPECT_NEAR(s_x[e].tau_1, s_y[e].tau_1, 1e-12);
          EXPECT_NEAR(s_x[e].tau_2, s_y[e].tau_2, 1e-12);
          EXPECT_NEAR(s_x[e].lambda_1, s_y[e].lambda_1, 1e-12);
        }
    }
}

TEST(ElasticForce, SingleTriangleUniaxialAndEquibiaxial)
{
  // A flat triangle in the x-y plane stretched by diag(s1, s2, 1): the
  // principal stretches are s1, s2 along x, y, and the tensions are the
  // closed forms of eqs. 5 and 7 (corrected), written out here.
  const ShellMesh mesh = CapsuleTest::single_triangle({0.1, 0.2, 0.},
                                                      {1.3, 0.4, 0.},
                                                      {0.5, 1.1, 0.});
  const double    G    = 1.7;
  for (const auto &[s1, s2] :
       std::vector<std::pair<double, double>>{{1.5, 1.}, {1.2, 1.2}, {0.8, 1.}})
    {
      Eigen::Matrix3Xd x = mesh.reference_positions();
      x.row(0) *= s1;
      x.row(1) *= s2;
      const double                            j = s1 * s2;
      std::vector<ElasticForce::ElementState> states;

      const NeoHookeanLaw nh(G);
      ElasticForce(mesh, nh).element_states(x, states);
      EXPECT_NEAR(states[0].lambda_1, std::max(s1, s2), 1e-13);
      EXPECT_NEAR(states[0].lambda_2, std::min(s1, s2), 1e-13);
      const double nh_x = G / j * (s1 * s1 - 1. / (j * j));
      const double nh_y = G / j * (s2 * s2 - 1. / (j * j));
      EXPECT_NEAR(states[0].tau_1, std::max(nh_x, nh_y), 1e-12);
      EXPECT_NEAR(states[0].tau_2, std::min(nh_x, nh_y), 1e-12);
      if (s1 != s2)
        {
          EXPECT_NEAR(std::abs(states[0].direction_1[s1 > s2 ? 0 : 1]),
                      1.,
                      1e-12);
        }

      for (const double C : {1., 10.})
        {
          const SkalakLaw sk(G, C);
          ElasticForce(mesh, sk).element_states(x, states);
          const double area = C * j * j * (j * j - 1.);
          const double sk_x = G / j * (s1 * s1 * (s1 * s1 - 1.) + area);
          const double sk_y = G / j * (s2 * s2 * (s2 * s2 - 1.) + area);
          EXPECT_NEAR(states[0].tau_1, std::max(sk_x, sk_y), 1e-11);
          EXPECT_NEAR(states[0].tau_2, std::min(sk_x, sk_y), 1e-11);
        }
    }
}

TEST(ElasticForce, InflatedSphereCarriesLaplacePressure)
{
  // Uniform stretch lambda of a sphere gives the isotropic tension tau;
  // equilibrium with an inner pressure p needs F_i = -p dV/dx_i at every
  // node (virtual work), where dV/dx_i is a third of the adjacent triangles'
  // area vectors. Laplace: p = 2 tau / (lambda R). Measured: the
  // area-weighted RMS of |F_i + p dV/dx_i| / |p dV/dx_i| halves with each
  // level, and the valence-6 nodes are within 0.3% from n = 4 on. The 12
  // valence-5 nodes of the icosahedron keep a 15% error at every level: the
  // constant-strain force there is the cotangent mean curvature, which does
  // not converge pointwise at irregular vertices (see doc/membrane.md).
  const double        lambda = 1.1, R = 1.;
  const NeoHookeanLaw law(1.);
  const double        p = 2. * law.tensions(lambda, lambda)[0] / (lambda * R);
  std::vector<double> rms, max_regular;
  for (const unsigned int level : {3u, 4u, 5u})
    {
      const ShellMesh        mesh = ShellMeshFactory::icosphere(level, R);
      const Eigen::Matrix3Xd x    = lambda * mesh.reference_positions();
      Eigen::Matrix3Xd       f;
      ElasticForce(mesh, law).compute(x, f);
      Eigen::Matrix3Xd          dV = Eigen::Matrix3Xd::Zero(3, x.cols());
      std::vector<unsigned int> valence(x.cols(), 0);
      for (const auto &tri : mesh.triangles())
        for (const unsigned int v : tri)
          {
            dV.col(v) += (x.col(tri[1]) - x.col(tri[0]))
                           .cross(x.col(tri[2]) - x.col(tri[0])) /
                         6.;
            ++valence[v];
          }
      double sum = 0, weight = 0, worst = 0;
      for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
        {
          const double a = dV.col(i).norm();
          const double e = (f.col(i) + p * dV.col(i)).norm() / (p * a);
          sum += e * e * a;
          weight += a;
          if (valence[i] == 6)
            worst = std::max(worst, e);
        }
      rms.push_back(std::sqrt(sum / weight));
      max_regular.push_back(worst);
    }
  EXPECT_LT(rms[1], 0.01) << "level 4";
  EXPECT_LT(max_regular[1], 0.01) << "level 4";
  EXPECT_GT(rms[0] / rms[1], 1.8);
  EXPECT_GT(rms[1] / rms[2], 1.8);
}



TEST(ElasticForce, InflatedNeoHookeanSphereAtLargeStretch)
{
  // The exact pressure of a spherical NH membrane at uniform stretch
  // lambda: dp = 2 G_s (1 - lambda^-6) / (lambda R) (Laplace with eq. 5).
  // The discrete pressure is the virtual work of a uniform dilation,
  // p_h = -sum_i F_i . x_i / (3 V_h); on the scaled icosphere every
  // triangle has the stretch lambda, so p_h / dp = A_h / (3 V_h) R, which
  // tends to 1 at second order in the edge length, whatever lambda
  // (measured: 3.9e-3, 9.7e-4, 2.4e-4 at levels 3-5 for every lambda here:
  // the force is exact for a uniform stretch, the error is the polyhedron's
  // area-to-volume ratio). ForceArea::current (dW/dx times the current
  // area) carries lambda^2 times that pressure: the stiffer membrane of the
  // codes that use it (doc/validation.md).
  const double        R = 1., G_s = 1.;
  const NeoHookeanLaw law(G_s);
  for (const double lambda : {1.1, 1.5, 2.0})
    {
      const double exact =
        2. * G_s * (1. - std::pow(lambda, -6.)) / (lambda * R);
      std::vector<double> error;
      for (const unsigned int level : {3u, 4u, 5u})
        {
          const ShellMesh        mesh   = ShellMeshFactory::icosphere(level, R);
          const Eigen::Matrix3Xd x      = lambda * mesh.reference_positions();
          double                 volume = 0;
          for (const auto &tri : mesh.triangles())
            volume +=
              x.col(tri[0]).dot(x.col(tri[1]).cross(x.col(tri[2]))) / 6.;
          Eigen::Matrix3Xd f, f_current;
          ElasticForce(mesh, law).compute(x, f);
          ElasticForce(mesh, law, ForceArea::current).compute(x, f_current);
          double work = 0, work_current = 0;
          for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
            {
              work += f.col(i).dot(x.col(i));
              work_current += f_current.col(i).dot(x.col(i));
            }
          const double p_h = -work / (3. * volume);
          error.push_back(std::abs(p_h / exact - 1.));
          EXPECT_NEAR(work_current / work, lambda * lambda, 1e-12)
            << "lambda " << lambda << ", level " << level;
        }
      EXPECT_LT(error[2], 3e-4) << "lambda " << lambda;
      EXPECT_GT(error[0] / error[1], 3.5) << "lambda " << lambda;
      EXPECT_GT(error[1] / error[2], 3.5) << "lambda " << lambda;
    }
}
