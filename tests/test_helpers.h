// Small helpers shared by the tests: meshes built without the validator
// (for single triangles) and reproducible random deformations.
#ifndef capsule_tests_test_helpers_h
#define capsule_tests_test_helpers_h

#include <capsule/membrane/shell_mesh.h>

#include <deal.II/grid/tria.h>

#include <Eigen/Geometry>

#include <random>

namespace CapsuleTest
{
  /** One triangle with the given corners, as a ShellMesh. */
  inline Capsule::ShellMesh
  single_triangle(const Eigen::Vector3d &a,
                  const Eigen::Vector3d &b,
                  const Eigen::Vector3d &c)
  {
    std::vector<dealii::Point<3>> points;
    for (const auto &p : {a, b, c})
      points.emplace_back(p[0], p[1], p[2]);
    std::vector<dealii::CellData<2>> cells(1, dealii::CellData<2>(3));
    cells[0].vertices = {0, 1, 2};
    auto tria         = std::make_unique<dealii::Triangulation<2, 3>>();
    tria->create_triangulation(points, cells, dealii::SubCellData());
    return Capsule::ShellMesh(std::move(tria));
  }

  /** x -> A x + noise, with a fixed seed: a generic large deformation. */
  inline Eigen::Matrix3Xd
  random_deformation(const Eigen::Matrix3Xd &x,
                     const double            noise,
                     const unsigned int      seed = 42)
  {
    std::mt19937                           rng(seed);
    std::uniform_real_distribution<double> u(-1., 1.);
    Eigen::Matrix3d                        A;
    A << 1.3, 0.2, -0.1, 0.1, 0.8, 0.15, -0.05, 0.1, 1.1;
    Eigen::Matrix3Xd y = A * x;
    for (int i = 0; i < y.cols(); ++i)
      for (int d = 0; d < 3; ++d)
        y(d, i) += noise * u(rng);
    return y;
  }

  /** -dE/dx at @p x by central differences of step @p h, for checking that
   * a force is the gradient of its energy. */
  template <typename Energy>
  Eigen::Matrix3Xd
  negative_gradient_by_differences(const Energy           &energy,
                                   const Eigen::Matrix3Xd &x,
                                   const double            h = 1e-6)
  {
    Eigen::Matrix3Xd gradient(3, x.cols());
    Eigen::Matrix3Xd y = x;
    for (int i = 0; i < x.cols(); ++i)
      for (int d = 0; d < 3; ++d)
        {
          y(d, i) += h;
          const double e_plus = energy(y);
          y(d, i) -= 2 * h;
          gradient(d, i) = -(e_plus - energy(y)) / (2 * h);
          y(d, i)        = x(d, i);
        }
    return gradient;
  }

  /** A proper rotation about a generic axis. */
  inline Eigen::Matrix3d
  rotation()
  {
    return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., -2., 0.5).normalized())
      .toRotationMatrix();
  }

  /** @p n nearly uniform points (a Fibonacci lattice) on the sphere of
   * radius @p r about @p c: nodes without a mesh, for the adaptive grid. */
  inline Eigen::Matrix3Xd
  sphere_points(const unsigned int n, const double r, const Eigen::Vector3d &c)
  {
    Eigen::Matrix3Xd x(3, n);
    const double     golden = M_PI * (3. - std::sqrt(5.));
    for (unsigned int j = 0; j < n; ++j)
      {
        const double z   = 1. - 2. * (j + 0.5) / n;
        const double rho = std::sqrt(1. - z * z);
        x.col(j)         = c + r * Eigen::Vector3d(rho * std::cos(golden * j),
                                           rho * std::sin(golden * j),
                                           z);
      }
    return x;
  }
} // namespace CapsuleTest

#endif
