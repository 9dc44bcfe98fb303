// The membrane-only equilibrium by overdamped relaxation: the energy falls
// at every step, a perturbed sphere returns to its reference, a spheroid at
// fixed volume becomes the sphere of that volume, and the volume's
// multiplier is the Laplace pressure of an inflated NH sphere; the stiffness
// estimate is the Hessian's, FIRE stops where the overdamped descent does,
// and small loads obey Clapeyron's theorem.
#include <capsule/membrane/cotangent_bending.h>
#include <capsule/membrane/membrane_relaxation.h>
#include <capsule/membrane/neo_hookean_law.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace Capsule;

namespace
{
  /** Largest |r_i - mean r| / mean r about the node mean. */
  double
  asphericity(const Eigen::Matrix3Xd &x)
  {
    const Eigen::Vector3d centre = x.rowwise().mean();
    const Eigen::VectorXd r      = (x.colwise() - centre).colwise().norm();
    return (r.array() - r.mean()).abs().maxCoeff() / r.mean();
  }

  /** Whether every energy is at most the one before (to round-off). */
  bool
  monotone(const std::vector<double> &e)
  {
    for (unsigned int n = 1; n < e.size(); ++n)
      if (e[n] > e[n - 1] + 1e-13 * std::abs(e[0]))
        return false;
    return true;
  }
  /** A NH icosphere of unit radius and G_s, with cotangent bending of
   * modulus kappa (none when 0), and its relaxation. */
  struct Membrane
  {
    Membrane(const unsigned int level, const double kappa)
      : mesh(ShellMeshFactory::icosphere(level, 1.))
      , law(1.)
      , elastic(mesh, law)
      , bending(mesh, kappa, 0.)
      , relaxation(mesh, elastic, kappa > 0 ? &bending : nullptr)
    {}

    const ShellMesh     mesh;
    const NeoHookeanLaw law;
    const ElasticForce  elastic;
    CotangentBending    bending;
    MembraneRelaxation  relaxation;
  };
} // namespace

TEST(MembraneRelaxation, PerturbedSphereReturnsToItsReference)
{
  // Level 2 (162 nodes): the explicit relaxation is stable below a step of
  // about 2 h^2/(200 kappa), and the slowest elastic mode needs ~1e4 steps.
  Membrane                               m(2, 0.05);
  const ShellMesh                       &mesh       = m.mesh;
  MembraneRelaxation                    &relaxation = m.relaxation;
  Eigen::Matrix3Xd                       x = mesh.reference_positions();
  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int i = 0; i < x.cols(); ++i)
    x.col(i) *= 1 + u(rng);
  const double start  = asphericity(x);
  const auto   result = relaxation.relax(
    x, Eigen::Matrix3Xd::Zero(3, x.cols()), 0.01, false, 1e-8, 60000);
  EXPECT_TRUE(monotone(result.energy));
  EXPECT_LT(result.residual, 1e-8) << result.steps << " steps";
  EXPECT_GT(start, 0.015);
  EXPECT_LT(asphericity(x), 2e-3);
}

TEST(MembraneRelaxation, SpheroidAtFixedVolumeBecomesTheInflatedSphere)
{
  // NH about the unit sphere plus bending (kappa = 0.1 G_s R^2, c0 = 0,
  // which exerts no force on a sphere): a 1 : 1 : 1.3 spheroid held at its
  // volume relaxes to the sphere of that volume, stretch l = 1.3^(1/3),
  // with the inner pressure 2 G_s (1 - l^-6)/(l R0) up to the polyhedron's
  // error, 1.6e-2 at this level (3.9e-3 at level 3, ElasticForce's test).
  Membrane            m(2, 0.1);
  const ShellMesh    &mesh       = m.mesh;
  MembraneRelaxation &relaxation = m.relaxation;
  Eigen::Matrix3Xd    x          = mesh.reference_positions();
  x.row(2) *= 1.3;
  Eigen::Matrix3Xd gradient;
  const double     v0     = mesh.volume_gradient(x, gradient);
  const auto       result = relaxation.relax(
    x, Eigen::Matrix3Xd::Zero(3, x.cols()), 5e-3, true, 1e-8, 60000);
  const double l = std::cbrt(1.3);
  std::cout << result.steps << " steps, pressure / Laplace's - 1 = "
            << result.pressure / (2 * (1 - std::pow(l, -6)) / l) - 1 << '\n';
  EXPECT_TRUE(monotone(result.energy));
  EXPECT_LT(result.residual, 1e-8) << result.steps << " steps";
  EXPECT_NEAR(mesh.volume_gradient(x, gradient) / v0, 1., 1e-10);
  EXPECT_LT(asphericity(x), 2e-3);
  EXPECT_NEAR(result.pressure / (2 * (1 - std::pow(l, -6)) / l), 1., 2e-2);
}

TEST(MembraneRelaxation, VolumeMultiplierIsTheLaplacePressure)
{
  // A NH sphere inflated to stretch 1.5 holds dp = 2 G (1 - l^-6)/(l R0):
  // the multiplier of the volume, to the polyhedron's error (4e-3 at this
  // level, ElasticForce's test).
  Membrane            m(3, 0.);
  const ShellMesh    &mesh       = m.mesh;
  MembraneRelaxation &relaxation = m.relaxation;
  const double        l          = 1.5;
  Eigen::Matrix3Xd    x          = l * mesh.reference_positions();
  const auto          result     = relaxation.relax(
    x, Eigen::Matrix3Xd::Zero(3, x.cols()), 1e-2, true, 1e-10, 20000);
  const double exact = 2 * (1 - std::pow(l, -6)) / l;
  EXPECT_LT(result.residual, 1e-10);
  EXPECT_NEAR(result.pressure / exact, 1., 6e-3);
}

namespace
{
  /** Opposite loads +-f e_x on the two nodes on the x axis. */
  Eigen::Matrix3Xd
  axial_pair(const Eigen::Matrix3Xd &x, const double f)
  {
    Eigen::Matrix3Xd loads = Eigen::Matrix3Xd::Zero(3, x.cols());
    Eigen::Index     tip, tail;
    x.row(0).maxCoeff(&tip);
    x.row(0).minCoeff(&tail);
    loads(0, tip)  = f;
    loads(0, tail) = -f;
    return loads;
  }
} // namespace

TEST(MembraneRelaxation, LargestStiffnessIsTheHessiansLargestEigenvalue)
{
  // Level 1 (42 nodes): the full Hessian by central differences of the
  // force, its largest eigenvalue by Eigen, at a stretched state with
  // bending; the power iteration of the class must find it.
  Membrane            m(1, 0.05);
  const ShellMesh    &mesh       = m.mesh;
  const ElasticForce &elastic    = m.elastic;
  MembraneRelaxation &relaxation = m.relaxation;
  CotangentBending   &bending    = m.bending;
  Eigen::Matrix3Xd    x          = mesh.reference_positions();
  x.row(0) *= 1.4;
  const int        n = 3 * x.cols();
  Eigen::MatrixXd  H(n, n);
  Eigen::Matrix3Xd plus, minus, f(3, x.cols()), g(3, x.cols());
  const double     e = 1e-6;
  for (int k = 0; k < n; ++k)
    {
      plus = minus = x;
      plus(k % 3, k / 3) += e;
      minus(k % 3, k / 3) -= e;
      elastic.compute(plus, f);
      bending.add_force(plus, f);
      elastic.compute(minus, g);
      bending.add_force(minus, g);
      H.col(k) =
        -Eigen::Map<const Eigen::VectorXd>(Eigen::Matrix3Xd(f - g).data(), n) /
        (2 * e);
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
    0.5 * (H + H.transpose()));
  const double exact    = eigen.eigenvalues().maxCoeff();
  const double estimate = relaxation.largest_stiffness(x, 200);
  EXPECT_NEAR(estimate / exact, 1., 1e-3) << exact;
}

TEST(MembraneRelaxation, FireReachesTheOverdampedEquilibrium)
{
  // A NH sphere with bending pulled by two opposite nodal loads at fixed
  // volume: the inertial descent must stop where the overdamped one does,
  // in far fewer steps.
  Membrane               m(2, 0.05);
  const ShellMesh       &mesh       = m.mesh;
  MembraneRelaxation    &relaxation = m.relaxation;
  const Eigen::Matrix3Xd loads = axial_pair(mesh.reference_positions(), 0.05);
  Eigen::Matrix3Xd       overdamped = mesh.reference_positions();
  Eigen::Matrix3Xd       inertial   = overdamped;
  const double           lambda     = relaxation.largest_stiffness(overdamped);
  const auto             slow =
    relaxation.relax(overdamped, loads, 1. / lambda, true, 1e-9, 400000);
  const auto fast = relaxation.minimize(
    inertial, loads, 0.5 / std::sqrt(lambda), true, 1e-9, 400000);
  std::cout << "overdamped " << slow.steps << " steps, FIRE " << fast.steps
            << '\n';
  EXPECT_LT(slow.residual, 1e-9);
  EXPECT_LT(fast.residual, 1e-9);
  EXPECT_LT(fast.steps * 5, slow.steps);
  EXPECT_LT((inertial - overdamped).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(inertial.row(0).maxCoeff(), 1.01); // it did stretch
}

TEST(MembraneRelaxation, SmallLoadsObeyClapeyron)
{
  // In the linear regime the stored energy is half the loads' work on the
  // displacement, E = u.f/2, with a relative error of first order in the
  // load: a check that the equilibrium and the energy belong together.
  // Elastic only: the discrete sphere is not a bending equilibrium, its
  // prestress would do work of first order.
  Membrane               m(2, 0.);
  const ShellMesh       &mesh       = m.mesh;
  const ElasticForce    &elastic    = m.elastic;
  MembraneRelaxation    &relaxation = m.relaxation;
  const Eigen::Matrix3Xd X          = mesh.reference_positions();
  std::vector<double>    error;
  for (const double f : {1e-3, 1e-4, 1e-5})
    {
      const Eigen::Matrix3Xd loads = axial_pair(X, f);
      Eigen::Matrix3Xd       x     = X;
      const auto             result =
        relaxation.minimize(x,
                            loads,
                            0.5 / std::sqrt(relaxation.largest_stiffness(x)),
                            false,
                            1e-4 * f * f,
                            400000);
      ASSERT_LT(result.residual, 1e-4 * f * f);
      const double work = 0.5 * (loads.array() * (x - X).array()).sum();
      ASSERT_GT(work, 0.);
      error.push_back(std::abs(elastic.energy(x) / work - 1.));
    }
  std::cout << "|E/W - 1| = " << error[0] << ", " << error[1] << ", "
            << error[2] << '\n';
  EXPECT_LT(error[1], 1e-2);
  EXPECT_NEAR(std::log10(error[1] / error[2]), 1., 0.1);
}

TEST(MembraneRelaxation, RigidGroupsMoveAsOneTranslation)
{
  // The nodes within 0.4 R of either pole, bonded: pulled apart at fixed
  // volume, each group keeps its shape to round-off while the membrane
  // between them stretches, and the equilibrium is reached.
  Membrane                               m(2, 0.05);
  const ShellMesh                       &mesh       = m.mesh;
  MembraneRelaxation                    &relaxation = m.relaxation;
  const Eigen::Matrix3Xd                 X = mesh.reference_positions();
  std::vector<std::vector<unsigned int>> groups(2);
  Eigen::Matrix3Xd loads = Eigen::Matrix3Xd::Zero(3, X.cols());
  for (int i = 0; i < X.cols(); ++i)
    for (const int side : {0, 1})
      if ((X.col(i) - Eigen::Vector3d(side ? -1. : 1., 0., 0.)).norm() < 0.4)
        groups[side].push_back(i);
  for (const int side : {0, 1})
    for (const unsigned int n : groups[side])
      loads(0, n) = (side ? -0.2 : 0.2) / groups[side].size();
  ASSERT_GT(groups[0].size(), 3u);
  relaxation.set_rigid_groups(groups);
  Eigen::Matrix3Xd x = X;
  const auto       result =
    relaxation.minimize(x,
                        loads,
                        0.5 / std::sqrt(relaxation.largest_stiffness(x)),
                        true,
                        1e-9,
                        100000);
  EXPECT_LT(result.residual, 1e-9);
  for (const auto &group : groups)
    {
      const Eigen::Vector3d shift = x.col(group[0]) - X.col(group[0]);
      for (const unsigned int n : group)
        EXPECT_LT((x.col(n) - X.col(n) - shift).norm(), 1e-12);
    }
  EXPECT_GT(x.row(0).maxCoeff() - x.row(0).minCoeff(), 2.02);
}
