// The finite-difference pressure operator: symmetry, the constant null
// space, and second-order convergence to an exact Neumann/periodic solution.
#include <capsule/fluid/finite_difference_pressure.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace Capsule;

namespace
{
  const double Lx = 2., Ly = 1., Lz = 1.;

  /** cos in x and z (periodic), cos(pi (y + Ly/2)/Ly): zero dp/dy on the
   * walls. */
  double
  exact(const double x, const double y, const double z)
  {
    return std::cos(2 * M_PI * x / Lx) * std::cos(M_PI * (y + Ly / 2) / Ly) *
           std::cos(2 * M_PI * z / Lz);
  }

  /** Max error of the discrete solution at n x n/2 x n/2 cells. */
  double
  max_error(const unsigned int n, unsigned int &iterations)
  {
    const CartesianGrid      grid(MPI_COMM_WORLD,
                             {{Lx, Ly, Lz}},
                             {{n, n / 2, n / 2}},
                             {{true, false, true}});
    FiniteDifferencePressure pressure(grid);
    const double k2 = std::pow(2 * M_PI / Lx, 2) + std::pow(M_PI / Ly, 2) +
                      std::pow(2 * M_PI / Lz, 2);
    dealii::TrilinosWrappers::MPI::Vector f(grid.locally_owned_dofs(),
                                            MPI_COMM_WORLD),
      p(f), p_exact(f);
    for (const auto dof : grid.locally_owned_dofs())
      {
        const auto ijk = grid.lattice_index(dof);
        double     x[3];
        for (unsigned int d = 0; d < 3; ++d)
          x[d] = grid.lower_corner()[d] + ijk[d] * grid.spacing(d);
        f[dof] = k2 * exact(x[0], x[1], x[2]);
        p_exact[dof] =
          grid.constraints().is_constrained(dof) ? 0. : exact(x[0], x[1], x[2]);
      }
    f.compress(dealii::VectorOperation::insert);
    p_exact.compress(dealii::VectorOperation::insert);
    iterations = pressure.solve(f, p, 1e-12).iterations;
    p -= p_exact;
    return p.linfty_norm();
  }
} // namespace

TEST(FiniteDifferencePressure, SymmetricPositiveDefinite)
{
  const CartesianGrid                   grid(MPI_COMM_WORLD,
                           {{Lx, Ly, Lz}},
                           {{8, 4, 4}},
                           {{true, false, true}});
  const FiniteDifferencePressure        pressure(grid);
  const auto                           &A = pressure.matrix();
  dealii::TrilinosWrappers::MPI::Vector ones(grid.locally_owned_dofs(),
                                             MPI_COMM_WORLD),
    result(ones), u(ones), v(ones), Au(ones), Av(ones);
  for (const auto dof : grid.locally_owned_dofs())
    {
      const bool copy = grid.constraints().is_constrained(dof);
      ones[dof]       = copy ? 0. : 1.;
      u[dof]          = copy ? 0. : std::sin(1. + dof);
      v[dof]          = copy ? 0. : std::cos(3. * dof);
    }
  ones.compress(dealii::VectorOperation::insert);
  u.compress(dealii::VectorOperation::insert);
  v.compress(dealii::VectorOperation::insert);
  // Constants lie in the null space except at the pinned DoF and its (at
  // most 6) lattice neighbours.
  A.vmult(result, ones);
  unsigned int n_nonzero = 0;
  for (const auto dof : grid.locally_owned_dofs())
    n_nonzero += std::abs(result[dof]) > 1e-12;
  EXPECT_LE(dealii::Utilities::MPI::sum(n_nonzero, MPI_COMM_WORLD), 7u);
  A.vmult(Au, u);
  A.vmult(Av, v);
  EXPECT_NEAR(Au * v, u * Av, 1e-12 * Au.l2_norm() * v.l2_norm());
  EXPECT_GT(Au * u, 0.);
}

TEST(FiniteDifferencePressure, SecondOrderConvergence)
{
  std::vector<double> errors;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      unsigned int iterations = 0;
      errors.push_back(max_error(n, iterations));
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "n = " << n << ": max error " << errors.back() << ", "
                  << iterations << " CG iterations" << std::endl;
      EXPECT_LT(iterations, 60u) << "n = " << n;
    }
  EXPECT_LT(errors.back(), 1e-2);
  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    EXPECT_NEAR(std::log2(errors[k] / errors[k + 1]), 2., 0.15)
      << errors[k] << " -> " << errors[k + 1];
}
