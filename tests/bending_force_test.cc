// The Helfrich bending schemes: the variational ones' forces are the exact
// gradient of their energy, conserve momentum, and converge to the continuum
// on a sphere and on a spheroid (energy, and the force density of the shape
// equation); the fitted scheme's nodal force converges pointwise.
#include <capsule/membrane/cotangent_bending.h>
#include <capsule/membrane/fitted_bending.h>
#include <capsule/membrane/juelicher_bending.h>
#include <capsule/membrane/shape_diagnostics.h>
#include <capsule/membrane/shell_mesh_factory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "test_helpers.h"

using namespace Capsule;

namespace
{
  using Maker = std::function<
    std::unique_ptr<BendingForce>(const ShellMesh &, double, double)>;

  struct Scheme
  {
    const char *name;
    Maker       make;
  };

  std::vector<Scheme>
  schemes()
  {
    return {{"juelicher",
             [](const ShellMesh &m, double k, double c) {
               return std::make_unique<JuelicherBending>(m, k, c);
             }},
            {"cotangent", [](const ShellMesh &m, double k, double c) {
               return std::make_unique<CotangentBending>(m, k, c);
             }}};
  }

  /**
   * The spheroid x^2/a^2 + y^2/a^2 + z^2/c^2 = 1 at polar angle u: mean
   * curvature H (> 0), Gaussian curvature K and the surface Laplacian of H,
   * from the closed forms of the principal curvatures of a surface of
   * revolution; Delta H by a fourth-order difference in u of the analytic
   * H(u) (error ~1e-10, far below the schemes').
   */
  struct Spheroid
  {
    double a, c;

    double
    q(double u) const
    {
      return a * a * std::cos(u) * std::cos(u) +
             c * c * std::sin(u) * std::sin(u);
    }

    double
    mean(double u) const
    {
      const double meridian = a * c / std::pow(q(u), 1.5);
      const double parallel = c / (a * std::sqrt(q(u)));
      return 0.5 * (meridian + parallel);
    }

    double
    gauss(double u) const
    {
      return (a * c / std::pow(q(u), 1.5)) * (c / (a * std::sqrt(q(u))));
    }

    /** Delta H = (1/q) (H'' + H' (cot u - q'/(2q))); 2 H''/q at a pole. */
    double
    laplacian_of_mean(double u) const
    {
      const double h = 1e-3;
      const auto   H = [&](double v) { return mean(v); };
      const double d1 =
        (-H(u + 2 * h) + 8 * H(u + h) - 8 * H(u - h) + H(u - 2 * h)) / (12 * h);
      const double d2 = (-H(u + 2 * h) + 16 * H(u + h) - 30 * H(u) +
                         16 * H(u - h) - H(u - 2 * h)) /
                        (12 * h * h);
      const double dq = 2 * (c * c - a * a) * std::sin(u) * std::cos(u);
      if (std::sin(u) < 1e-6)
        return 2 * d2 / q(u);
      return (d2 + d1 * (std::cos(u) / std::sin(u) - dq / (2 * q(u)))) / q(u);
    }

    /** The outward unit normal at the point p of the spheroid. */
    Eigen::Vector3d
    normal(const Eigen::Vector3d &p) const
    {
      return Eigen::Vector3d(p[0] / (a * a), p[1] / (a * a), p[2] / (c * c))
        .normalized();
    }

    double
    polar_angle(const Eigen::Vector3d &p) const
    {
      return std::atan2(std::hypot(p[0] / a, p[1] / a), p[2] / c);
    }
  };

  /** A smooth test velocity for the weak (power) error. */
  Eigen::Vector3d
  test_field(const Eigen::Vector3d &p)
  {
    return Eigen::Vector3d(p[0] + 0.3 * p[0] * p[1],
                           p[1] * p[1] + 0.5 * p[2],
                           p[2] * p[2] * p[2] - 0.2 * p[0]);
  }

  /** oint f . v dA of the exact force density f of @p shape against
   * test_field(), by Gauss-Legendre in u and the trapezoidal rule in phi
   * (both converged to round-off at this size). */
  double
  exact_power(const Spheroid &shape, double kappa, double c0)
  {
    const unsigned int  nu = 200, nphi = 256;
    std::vector<double> nodes(nu), weights(nu);
    // Gauss-Legendre on [-1, 1] by Newton on P_n.
    for (unsigned int i = 0; i < nu; ++i)
      {
        double t = std::cos(M_PI * (i + 0.75) / (nu + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it)
          {
            double p0 = 1, p1 = t;
            for (unsigned int k = 2; k <= nu; ++k)
              {
                const double p2 = ((2. * k - 1) * t * p1 - (k - 1.) * p0) / k;
                p0              = p1;
                p1              = p2;
              }
            dp              = nu * (t * p1 - p0) / (t * t - 1);
            const double dt = p1 / dp;
            t -= dt;
            if (std::abs(dt) < 1e-15)
              break;
          }
        nodes[i]   = t;
        weights[i] = 2 / ((1 - t * t) * dp * dp);
      }
    double sum = 0;
    for (unsigned int i = 0; i < nu; ++i)
      {
        const double u  = 0.5 * M_PI * (nodes[i] + 1);
        const double h  = shape.mean(u);
        const double k  = shape.gauss(u);
        const double fn = kappa * (2 * shape.laplacian_of_mean(u) +
                                   (2 * h - c0) * (2 * h * h - 2 * k + c0 * h));
        const double dA = shape.a * std::sin(u) * std::sqrt(shape.q(u));
        for (unsigned int j = 0; j < nphi; ++j)
          {
            const double          phi = 2 * M_PI * j / nphi;
            const Eigen::Vector3d p(shape.a * std::sin(u) * std::cos(phi),
                                    shape.a * std::sin(u) * std::sin(phi),
                                    shape.c * std::cos(u));
            sum += 0.5 * M_PI * weights[i] * (2 * M_PI / nphi) * dA * fn *
                   shape.normal(p).dot(test_field(p));
          }
      }
    return sum;
  }

  /** The icosphere of @p level stretched onto the spheroid. */
  Eigen::Matrix3Xd
  on_spheroid(const ShellMesh &mesh, const Spheroid &s)
  {
    Eigen::Matrix3Xd x = mesh.reference_positions();
    x.row(0) *= s.a;
    x.row(1) *= s.a;
    x.row(2) *= s.c;
    return x;
  }

  double
  mean_edge(const ShellMesh &mesh, const Eigen::Matrix3Xd &x)
  {
    double       sum = 0;
    unsigned int n   = 0;
    for (const auto &t : mesh.triangles())
      for (unsigned int c = 0; c < 3; ++c, ++n)
        sum += (x.col(t[c]) - x.col(t[(c + 1) % 3])).norm();
    return sum / n;
  }
} // namespace

TEST(BendingForce, ForcesAreTheNegativeEnergyGradient)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(2, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.02);
  for (const Scheme &s : schemes())
    for (const double c0 : {0., 1.3})
      {
        auto             bending = s.make(mesh, 0.7, c0);
        Eigen::Matrix3Xd f       = Eigen::Matrix3Xd::Zero(3, x.cols());
        const double     e       = bending->add_force(x, f);
        EXPECT_NEAR(e, bending->energy(x), 1e-12 * e);
        const Eigen::Matrix3Xd fd =
          CapsuleTest::negative_gradient_by_differences(
            [&](const Eigen::Matrix3Xd &y) { return bending->energy(y); }, x);
        const double error =
          (f - fd).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff();
        EXPECT_LT(error, 1e-6) << s.name << " c0 " << c0;
      }
}

TEST(BendingForce, ForcesConserveMomentumAndAngularMomentum)
{
  const ShellMesh        mesh = ShellMeshFactory::icosphere(3, 1.);
  const Eigen::Matrix3Xd x =
    CapsuleTest::random_deformation(mesh.reference_positions(), 0.01);
  for (const Scheme &s : schemes())
    {
      auto             bending = s.make(mesh, 1., 0.8);
      Eigen::Matrix3Xd f       = Eigen::Matrix3Xd::Zero(3, x.cols());
      bending->add_force(x, f);
      Eigen::Vector3d torque = Eigen::Vector3d::Zero();
      for (int i = 0; i < x.cols(); ++i)
        torque += x.col(i).cross(f.col(i));
      const double scale = f.cwiseAbs().maxCoeff() * x.cols();
      EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * scale) << s.name;
      EXPECT_LT(torque.norm(), 1e-12 * scale) << s.name;
    }
}

namespace
{
  /** log(e_coarse / e_fine) / log(h_coarse / h_fine) of the last two. */
  double
  last_order(const std::vector<double> &error, const std::vector<double> &h)
  {
    const unsigned int l = error.size() - 1;
    return std::log(error[l - 1] / error[l]) / std::log(h[l - 1] / h[l]);
  }

  /** The continuum force density's normal component on the spheroid. */
  double
  shape_equation_force(const Spheroid &shape, double u, double kappa, double c0)
  {
    const double h = shape.mean(u), k = shape.gauss(u);
    return kappa * (2 * shape.laplacian_of_mean(u) +
                    (2 * h - c0) * (2 * h * h - 2 * k + c0 * h));
  }
} // namespace

TEST(BendingForce, SphereConvergesToTheContinuum)
{
  // c0 = 0: E = 8 pi kappa at every radius, and the force vanishes
  // (2H^2 - 2K = 0, Delta H = 0); c0 = 2/R: E = 0.
  const double R = 1.3, kappa = 0.4;
  for (const Scheme &s : schemes())
    {
      std::vector<double> error_energy, error_zero, force, edge;
      for (unsigned int level = 2; level <= 5; ++level)
        {
          const ShellMesh  mesh = ShellMeshFactory::icosphere(level, R);
          const auto      &x    = mesh.reference_positions();
          auto             flat = s.make(mesh, kappa, 0.);
          Eigen::Matrix3Xd f    = Eigen::Matrix3Xd::Zero(3, x.cols());
          const double     e    = flat->add_force(x, f);
          error_energy.push_back(std::abs(e / (8 * M_PI * kappa) - 1.));
          std::vector<double> H, A;
          flat->curvature(x, H, A);
          double largest = 0;
          for (int i = 0; i < x.cols(); ++i)
            largest = std::max(largest, f.col(i).norm() / A[i]);
          // Against the scale of one term of the shape equation, 8 kappa/R^3.
          force.push_back(largest / (8 * kappa / (R * R * R)));
          error_zero.push_back(s.make(mesh, kappa, 2. / R)->energy(x) /
                               (8 * M_PI * kappa));
          edge.push_back(mean_edge(mesh, x));
          std::cout << s.name << " level " << level << ": |E/(8 pi kappa) - 1| "
                    << error_energy.back() << ", E(c0 = 2/R)/(8 pi kappa) "
                    << error_zero.back() << ", max |f_i|/A_i / (8 kappa/R^3) "
                    << force.back() << '\n';
        }
      EXPECT_GT(last_order(error_energy, edge), 1.95) << s.name;
      EXPECT_LT(error_energy.back(), 5e-4) << s.name;
      EXPECT_GT(last_order(error_zero, edge), 1.95) << s.name;
      EXPECT_LT(error_zero.back(), 5e-5) << s.name;
      // The nodal force density does not vanish with refinement
      // (doc/membrane.md): bounded for the cotangent scheme, growing as
      // 1/h^2 for Juelicher's on the icosphere's irregular nodes.
      if (std::string(s.name) == "cotangent")
        {
          EXPECT_LT(*std::max_element(force.begin(), force.end()), 0.05);
        }
    }
}

TEST(BendingForce, SpheroidForceConvergesAsTheFluidSeesIt)
{
  // The icosphere stretched onto a prolate spheroid 1 : 1 : 1.6 with c0 =
  // 0.5/R. The curvature converges at order 1 pointwise, the force's power
  // on a smooth velocity (what the spread force does to the fluid) at
  // order 2; the nodal force density itself does not converge
  // (doc/membrane.md).
  const Spheroid shape{1., 1.6};
  const double   kappa = 1., c0 = 0.5;
  const double   power = exact_power(shape, kappa, c0);
  for (const Scheme &s : schemes())
    {
      std::vector<double> error_pointwise, error_smoothed, error_h, error_power,
        edge;
      for (unsigned int level = 2; level <= 6; ++level)
        {
          const ShellMesh        mesh = ShellMeshFactory::icosphere(level, 1.);
          const Eigen::Matrix3Xd x    = on_spheroid(mesh, shape);
          auto                   bending = s.make(mesh, kappa, c0);
          Eigen::Matrix3Xd       f       = Eigen::Matrix3Xd::Zero(3, x.cols());
          bending->add_force(x, f);
          std::vector<double> H, A;
          bending->curvature(x, H, A);
          const auto exact = [&](int i) {
            const double u = shape.polar_angle(x.col(i));
            return Eigen::Vector3d(shape_equation_force(shape, u, kappa, c0) *
                                   shape.normal(x.col(i)));
          };
          double sum_e = 0, sum_f = 0, sum_h = 0, sum_hh = 0, discrete = 0;
          for (int i = 0; i < x.cols(); ++i)
            {
              const double          u  = shape.polar_angle(x.col(i));
              const double          h  = shape.mean(u);
              const Eigen::Vector3d fi = exact(i);
              sum_e += A[i] * (f.col(i) / A[i] - fi).squaredNorm();
              sum_f += A[i] * fi.squaredNorm();
              sum_h += A[i] * (H[i] - h) * (H[i] - h);
              sum_hh += A[i] * h * h;
              discrete += f.col(i).dot(test_field(x.col(i)));
            }
          // Spread with a cosine kernel of radius three mean edges and
          // compared at the node (a bias of the radius squared), on about
          // 600 sampled nodes.
          const double w     = 3 * mean_edge(mesh, x);
          double       sum_s = 0, sum_sf = 0;
          const int    stride = std::max<int>(1, x.cols() / 600);
          for (int i = 0; i < x.cols(); i += stride)
            {
              Eigen::Vector3d spread = Eigen::Vector3d::Zero();
              double          weight = 0;
              for (int j = 0; j < x.cols(); ++j)
                {
                  const double r = (x.col(j) - x.col(i)).norm() / w;
                  if (r < 1)
                    {
                      spread += (1 + std::cos(M_PI * r)) * f.col(j);
                      weight += (1 + std::cos(M_PI * r)) * A[j];
                    }
                }
              sum_s += A[i] * (spread / weight - exact(i)).squaredNorm();
              sum_sf += A[i] * exact(i).squaredNorm();
            }
          error_pointwise.push_back(std::sqrt(sum_e / sum_f));
          error_smoothed.push_back(std::sqrt(sum_s / sum_sf));
          error_h.push_back(std::sqrt(sum_h / sum_hh));
          error_power.push_back(std::abs(discrete / power - 1));
          edge.push_back(mean_edge(mesh, x));
          std::cout << s.name << " level " << level << ", mean edge "
                    << edge.back() << ": L2 errors H " << error_h.back()
                    << ", f_i/A_i " << error_pointwise.back()
                    << ", f spread over 3 edges " << error_smoothed.back()
                    << "; power " << error_power.back() << '\n';
        }
      EXPECT_GT(last_order(error_h, edge), 0.95) << s.name;
      EXPECT_LT(error_h.back(), 3e-3) << s.name;
      EXPECT_GT(last_order(error_power, edge), 1.9) << s.name;
      EXPECT_LT(error_power.back(), 2e-3) << s.name;
    }
}

TEST(BendingForce, BiconcaveCurvatureConverges)
{
  // The Evans-Fung red cell (R = 1): the meridian rho = sin u, z = cos u
  // P(sin^2 u)/2 of the icosphere's polar angle u, its mean curvature from
  // the meridian's derivatives (fourth-order differences of the closed
  // form); H changes sign across the dimple.
  const std::array<double, 3> c = {{0.2072, 2.0026, -1.1228}};
  const auto                  z = [&](double u) {
    const double s = std::sin(u) * std::sin(u);
    return 0.5 * std::cos(u) * (c[0] + c[1] * s + c[2] * s * s);
  };
  const auto mean = [&](double u) {
    const double e = 1e-3;
    const double z1 =
      (-z(u + 2 * e) + 8 * z(u + e) - 8 * z(u - e) + z(u - 2 * e)) / (12 * e);
    const double z2 = (-z(u + 2 * e) + 16 * z(u + e) - 30 * z(u) +
                       16 * z(u - e) - z(u - 2 * e)) /
                      (12 * e * e);
    const double r1 = std::cos(u), r2 = -std::sin(u);
    const double s        = std::hypot(r1, z1);
    const double meridian = (z1 * r2 - r1 * z2) / (s * s * s);
    // At the poles the parallel curvature equals the meridian's.
    const double parallel =
      std::sin(u) < 1e-6 ? meridian : -z1 / (s * std::sin(u));
    return 0.5 * (meridian + parallel);
  };
  for (const Scheme &s : schemes())
    {
      std::vector<double> error, edge;
      for (unsigned int level = 3; level <= 6; ++level)
        {
          const ShellMesh     mesh = ShellMeshFactory::biconcave(level, 1., c);
          const auto         &x    = mesh.reference_positions();
          auto                bending = s.make(mesh, 1., 0.);
          std::vector<double> H, A;
          bending->curvature(x, H, A);
          double sum = 0, norm = 0;
          for (int i = 0; i < x.cols(); ++i)
            {
              const double r = std::hypot(x(0, i), x(1, i));
              const double cu =
                2 * x(2, i) / (c[0] + c[1] * r * r + c[2] * r * r * r * r);
              const double h = mean(std::atan2(r, cu));
              sum += A[i] * (H[i] - h) * (H[i] - h);
              norm += A[i] * h * h;
            }
          error.push_back(std::sqrt(sum / norm));
          edge.push_back(mean_edge(mesh, x));
          std::cout << s.name << " biconcave level " << level << ", mean edge "
                    << edge.back() << ": H L2 error " << error.back() << '\n';
        }
      EXPECT_GT(last_order(error, edge), 0.9) << s.name;
    }
  const ShellMesh        cell = ShellMeshFactory::biconcave(5, 1., c);
  const ShapeDiagnostics shape(cell, cell.reference_positions());
  std::cout << "biconcave: area " << shape.area << ", volume " << shape.volume
            << ", reduced volume "
            << shape.volume /
                 (4 * M_PI / 3 * std::pow(shape.area / (4 * M_PI), 1.5))
            << '\n';
}

namespace
{
  /** Relative L2 (area-weighted) and largest errors of the fitted force
   * density against the shape equation on the spheroid @p shape, and the
   * largest relative error of H. */
  std::array<double, 3>
  fitted_force_errors(const ShellMesh        &mesh,
                      const Eigen::Matrix3Xd &x,
                      const Spheroid         &shape,
                      double                  c0)
  {
    FittedBending       bending(mesh, 1., c0);
    Eigen::Matrix3Xd    f = Eigen::Matrix3Xd::Zero(3, x.cols());
    std::vector<double> H, A;
    bending.add_force(x, f);
    bending.curvature(x, H, A);
    double sum = 0, norm = 0, largest = 0, largest_exact = 0, mean = 0;
    for (int i = 0; i < x.cols(); ++i)
      {
        const Eigen::Vector3d exact =
          shape_equation_force(shape, shape.polar_angle(x.col(i)), 1., c0) *
          shape.normal(x.col(i));
        const double e = (f.col(i) / A[i] - exact).norm();
        sum += A[i] * e * e;
        norm += A[i] * exact.squaredNorm();
        largest = std::max(largest, e);
        mean    = std::max(
          mean, std::abs(H[i] / shape.mean(shape.polar_angle(x.col(i))) - 1));
        largest_exact = std::max(largest_exact, exact.norm());
      }
    return {{std::sqrt(sum / norm), largest / largest_exact, mean}};
  }
} // namespace

TEST(BendingForce, ReferenceShapeIsFreeOfBendingAndStaysAGradient)
{
  // Bending about the Evans-Fung cell (c0 at each node its own 2H there):
  // the cell has no bending energy or force, a deformed cell's force is
  // still the exact gradient, and a sphere's own curvature differs from the
  // uniform c0 R = 2 only by the scheme's discretization error, in the
  // energy of a spheroid 1.1 : 1.1 : 0.9 (cotangent scheme).
  const std::array<double, 3> c    = {{0.2072, 2.0026, -1.1228}};
  const ShellMesh             cell = ShellMeshFactory::biconcave(2, 1., c);
  const Eigen::Matrix3Xd     &x0   = cell.reference_positions();
  const Eigen::Matrix3Xd      x    = CapsuleTest::random_deformation(x0, 0.02);
  for (const Scheme &s : schemes())
    {
      auto             flat = s.make(cell, 0.7, 0.);
      auto             own  = s.make(cell, 0.7, 0.);
      Eigen::Matrix3Xd f    = Eigen::Matrix3Xd::Zero(3, x0.cols());
      own->prefer_curvature_of(x0);
      Eigen::Matrix3Xd f_flat = f;
      const double     e_flat = flat->add_force(x0, f_flat);
      EXPECT_GT(e_flat, 1.) << s.name;
      EXPECT_LT(std::abs(own->add_force(x0, f)), 1e-14 * e_flat) << s.name;
      EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12 * f_flat.cwiseAbs().maxCoeff())
        << s.name;

      f.setZero();
      const double e = own->add_force(x, f);
      EXPECT_GT(e, 1e-3 * e_flat) << s.name;
      const Eigen::Matrix3Xd fd = CapsuleTest::negative_gradient_by_differences(
        [&](const Eigen::Matrix3Xd &y) { return own->energy(y); }, x);
      EXPECT_LT((f - fd).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 1e-6)
        << s.name;
    }

  std::vector<double> error, h;
  for (const unsigned int level : {3u, 4u})
    {
      const ShellMesh sphere = ShellMeshFactory::icosphere(level, 1.);
      const Spheroid  shape{1.1, 0.9};
      const auto      y       = on_spheroid(sphere, shape);
      auto            own     = schemes()[1].make(sphere, 1., 0.);
      auto            uniform = schemes()[1].make(sphere, 1., 2.);
      own->prefer_curvature_of(sphere.reference_positions());
      const double e = uniform->energy(y);
      error.push_back(std::abs(own->energy(y) - e) / e);
      h.push_back(mean_edge(sphere, sphere.reference_positions()));
    }
  std::cout << "reference-shape against uniform c0 R = 2 on a spheroid: "
            << error[0] << ", " << error[1] << std::endl;
  // Measured 2.7e-5 and 4.0e-6 at levels 3 and 4: order 2.8.
  EXPECT_LT(error[1], 1e-4);
  EXPECT_GT(last_order(error, h), 2.);

  auto fitted = std::make_unique<FittedBending>(cell, 1., 0.);
  EXPECT_THROW(fitted->prefer_curvature_of(x0), std::logic_error);
}

TEST(BendingForce, FittedForceConvergesPointwise)
{
  // The shape equation from quartic fits (doc/membrane.md): on the
  // icosphere stretched onto the spheroid 1 : 1 : 1.6 with c0 = 0.5/R the
  // nodal force density converges in L2 at order ~2 (the lattice is
  // locally symmetric almost everywhere) and at its largest at order >= 1,
  // where no variational scheme converges at all; H at order 3.
  const Spheroid      shape{1., 1.6};
  std::vector<double> l2, largest, mean, edge;
  for (unsigned int level = 2; level <= 6; ++level)
    {
      const ShellMesh        mesh = ShellMeshFactory::icosphere(level, 1.);
      const Eigen::Matrix3Xd x    = on_spheroid(mesh, shape);
      const auto             e    = fitted_force_errors(mesh, x, shape, 0.5);
      l2.push_back(e[0]);
      largest.push_back(e[1]);
      mean.push_back(e[2]);
      edge.push_back(mean_edge(mesh, x));
      std::cout << "fitted level " << level << ", mean edge " << edge.back()
                << ": f_i/A_i against the shape equation, L2 " << l2.back()
                << ", largest " << largest.back() << "; H, largest "
                << mean.back() << '\n';
    }
  EXPECT_GT(last_order(l2, edge), 1.7);
  EXPECT_GT(last_order(largest, edge), 1.0);
  EXPECT_LT(l2.back(), 6e-3);
  EXPECT_LT(largest.back(), 7e-3);
  EXPECT_GT(last_order(mean, edge), 2.5);
}

TEST(BendingForce, FittedForceConvergesOnAnIrregularMesh)
{
  // The same spheroid with every node moved along the surface by a random
  // quarter of an edge, drawn afresh at each level: no symmetry left, so
  // the fit's order 1 shows in L2. The largest error falls more slowly
  // (order 0.6-0.9 here, at least 1/2 asserted): the worst-shaped
  // neighbourhood of a random mesh gets worse as the mesh grows. The total
  // force, not zero by construction, falls with the error.
  const Spheroid                   shape{1., 1.6};
  std::mt19937                     random(7);
  std::normal_distribution<double> normal(0., 1.);
  std::vector<double>              l2, largest, total, edge;
  for (unsigned int level = 3; level <= 6; ++level)
    {
      const ShellMesh  mesh = ShellMeshFactory::icosphere(level, 1.);
      Eigen::Matrix3Xd y    = mesh.reference_positions();
      const double     h    = mean_edge(mesh, y);
      for (int i = 0; i < y.cols(); ++i)
        {
          Eigen::Vector3d d(normal(random), normal(random), normal(random));
          d -= d.dot(y.col(i)) * y.col(i);
          y.col(i) = (y.col(i) + 0.25 * h * d).normalized();
        }
      Eigen::Matrix3Xd z = y;
      z.row(0) *= shape.a;
      z.row(1) *= shape.a;
      z.row(2) *= shape.c;
      const auto       e = fitted_force_errors(mesh, z, shape, 0.5);
      FittedBending    bending(mesh, 1., 0.5);
      Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, z.cols());
      bending.add_force(z, f);
      double magnitude = 0;
      for (int i = 0; i < f.cols(); ++i)
        magnitude += f.col(i).norm();
      l2.push_back(e[0]);
      largest.push_back(e[1]);
      total.push_back(f.rowwise().sum().norm() / magnitude);
      edge.push_back(mean_edge(mesh, z));
      std::cout << "fitted, jittered level " << level << ", mean edge "
                << edge.back() << ": L2 " << l2.back() << ", largest "
                << largest.back() << ", |sum f| / sum |f| " << total.back()
                << '\n';
    }
  const unsigned int l = edge.size() - 1;
  EXPECT_GT(std::log(l2[l - 2] / l2[l]) / std::log(edge[l - 2] / edge[l]), 0.9);
  EXPECT_LT(largest[l] / largest[l - 2], 0.5);
  EXPECT_LT(total[l], 1e-3);
}

TEST(BendingForce, FittedSphereIsForceFree)
{
  // c0 = 0: the force density vanishes and E -> 8 pi kappa; c0 = 2/R:
  // E -> 0. Both at order 2, from the fitted H's order-3 error.
  const double        R = 1.3, kappa = 0.4;
  std::vector<double> force, energy, zero, edge;
  for (unsigned int level = 3; level <= 6; ++level)
    {
      const ShellMesh     mesh = ShellMeshFactory::icosphere(level, R);
      const auto         &x    = mesh.reference_positions();
      FittedBending       flat(mesh, kappa, 0.);
      Eigen::Matrix3Xd    f = Eigen::Matrix3Xd::Zero(3, x.cols());
      std::vector<double> H, A;
      energy.push_back(std::abs(flat.add_force(x, f) / (8 * M_PI * kappa) - 1));
      flat.curvature(x, H, A);
      double largest = 0;
      for (int i = 0; i < x.cols(); ++i)
        largest = std::max(largest, f.col(i).norm() / A[i]);
      force.push_back(largest / (8 * kappa / (R * R * R)));
      zero.push_back(FittedBending(mesh, kappa, 2. / R).energy(x) /
                     (8 * M_PI * kappa));
      edge.push_back(mean_edge(mesh, x));
      std::cout << "fitted sphere level " << level << ": |E/(8 pi kappa) - 1| "
                << energy.back() << ", E(c0 = 2/R)/(8 pi kappa) " << zero.back()
                << ", max |f_i|/A_i / (8 kappa/R^3) " << force.back() << '\n';
    }
  EXPECT_GT(last_order(force, edge), 1.9);
  EXPECT_LT(force.back(), 2e-3);
  EXPECT_GT(last_order(energy, edge), 1.9);
  EXPECT_LT(energy.back(), 1e-4);
  EXPECT_LT(zero.back(), 1e-8);
}

TEST(BendingForce, FittedNeedsTwoRingsOfFourteenNodes)
{
  // The icosahedron: 10 nodes within two edges of each node.
  const ShellMesh mesh = ShellMeshFactory::icosphere(0, 1.);
  try
    {
      FittedBending bending(mesh, 1., 0.);
      FAIL() << "no error on the icosahedron";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("node 0 has 10 nodes"),
                std::string::npos);
      EXPECT_NE(std::string(e.what()).find("at least 14"), std::string::npos);
    }
}

TEST(BendingForce, FittedForceResolvesTheKinksOfACubicSpline)
{
  // Why `Bending model = fitted` is refused with membrane edges below the
  // fluid spacing: a membrane moved by a cubic B-spline velocity is C^2,
  // its third derivative jumping on the grid's planes. On a sphere
  // perturbed radially by such a spline of knot spacing D (0.15R) the
  // fitted force density's largest value doubles with each refinement
  // below D (it resolves the delta-like fourth derivative), while on a
  // smooth perturbation of the same size and scale it converges.
  const double D = 0.15, amplitude = 3e-3;
  const auto   b3 = [](double t) {
    t = std::abs(t);
    return t < 1 ? 2. / 3 - t * t + 0.5 * t * t * t :
                     (t < 2 ? (2 - t) * (2 - t) * (2 - t) / 6 : 0.);
  };
  std::mt19937                     random(3);
  std::normal_distribution<double> normal(0., 1.);
  std::vector<double>              coefficient(40);
  for (double &c : coefficient)
    c = normal(random);
  const std::function<double(double)> spline = [&](double z) {
    double s = 0;
    for (int k = 0; k < 40; ++k)
      s += coefficient[k] * b3((z - (k - 20) * D) / D);
    return s;
  };
  const std::function<double(double)> smooth = [&](double z) {
    return std::sin(2 * M_PI * z / (4 * D)) +
           0.5 * std::cos(2 * M_PI * z / (2.7 * D));
  };
  for (const auto &[name, shape] :
       {std::make_pair("spline", spline), std::make_pair("smooth", smooth)})
    {
      std::vector<double> largest;
      for (unsigned int level = 4; level <= 6; ++level)
        {
          const ShellMesh  mesh = ShellMeshFactory::icosphere(level, 1.);
          Eigen::Matrix3Xd x    = mesh.reference_positions();
          for (int i = 0; i < x.cols(); ++i)
            x.col(i) *= 1 + amplitude * shape(x(2, i));
          FittedBending       bending(mesh, 1., 0.);
          Eigen::Matrix3Xd    f = Eigen::Matrix3Xd::Zero(3, x.cols());
          std::vector<double> H, A;
          bending.add_force(x, f);
          bending.curvature(x, H, A);
          double m = 0;
          for (int i = 0; i < x.cols(); ++i)
            m = std::max(m, f.col(i).norm() / A[i]);
          largest.push_back(m);
          std::cout << name << " perturbation, level " << level
                    << ", mean edge / D " << mean_edge(mesh, x) / D
                    << ": max |f_i|/A_i " << m << '\n';
        }
      if (std::string(name) == "spline")
        EXPECT_GT(largest[2] / largest[0], 3.);
      else
        EXPECT_LT(largest[2] / largest[0], 1.3);
    }
}
