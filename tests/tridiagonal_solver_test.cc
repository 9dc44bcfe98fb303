// Line solvers of the ADI sweeps against dense LU on random diagonally
// dominant systems, plain and periodic, including the smallest sizes.
#include <capsule/fluid/tridiagonal_solver.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

using Capsule::TridiagonalSolver;

namespace
{
  void
  check(const bool periodic, const unsigned int n, std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> u(-1., 1.);
    std::vector<double>                    lower(n), diag(n), upper(n), x(n);
    Eigen::MatrixXd                        A = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd                        b(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        lower[i] = u(rng);
        upper[i] = u(rng);
        diag[i]  = 2.5 + u(rng);
        b[i] = x[i] = u(rng);
        A(i, i)     = diag[i];
        if (i > 0)
          A(i, i - 1) = lower[i];
        else if (periodic)
          A(0, n - 1) = lower[0];
        if (i + 1 < n)
          A(i, i + 1) = upper[i];
        else if (periodic)
          A(n - 1, 0) = upper[n - 1];
      }
    TridiagonalSolver solver(n + 5);
    if (periodic)
      solver.solve_periodic(
        lower.data(), diag.data(), upper.data(), x.data(), n);
    else
      solver.solve(lower.data(), diag.data(), upper.data(), x.data(), n);
    const Eigen::VectorXd exact = A.partialPivLu().solve(b);
    for (unsigned int i = 0; i < n; ++i)
      EXPECT_NEAR(x[i], exact[i], 1e-13 * (1. + exact.cwiseAbs().maxCoeff()))
        << (periodic ? "periodic" : "plain") << " n = " << n << " i = " << i;
  }
} // namespace

TEST(TridiagonalSolver, MatchesDenseSolve)
{
  std::mt19937 rng(7);
  for (const unsigned int n : {1u, 2u, 5u, 48u, 96u})
    check(false, n, rng);
}

TEST(TridiagonalSolver, PeriodicMatchesDenseSolve)
{
  std::mt19937 rng(11);
  for (const unsigned int n : {3u, 4u, 17u, 96u})
    check(true, n, rng);
}

TEST(TridiagonalSolver, PeriodicConstantLineIsExact)
{
  // (1/dt) u - (u_{i-1} - 2u_i + u_{i+1})/h^2 = u/dt for constant u: the
  // second difference of a constant on a periodic line is zero.
  const unsigned int  n  = 32;
  const double        dt = 0.1, h2 = 0.01;
  std::vector<double> lower(n, -1. / h2), upper(n, -1. / h2),
    diag(n, 1. / dt + 2. / h2), x(n, 3. / dt);
  TridiagonalSolver solver(n);
  solver.solve_periodic(lower.data(), diag.data(), upper.data(), x.data(), n);
  for (const double v : x)
    EXPECT_NEAR(v, 3., 1e-13);
}

TEST(TridiagonalSolver, BatchesEqualSingleSolves)
{
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  const unsigned int                     n = 13, batch = 7;
  for (const bool periodic : {false, true})
    {
      std::vector<double> lower(n * batch), diag(n * batch), upper(n * batch),
        x(n * batch);
      for (unsigned int q = 0; q < n * batch; ++q)
        {
          lower[q] = u(rng);
          upper[q] = u(rng);
          diag[q]  = 2.5 + u(rng);
          x[q]     = u(rng);
        }
      std::vector<double> expected = x;
      TridiagonalSolver   single(n), batched(n * batch);
      for (unsigned int b = 0; b < batch; ++b)
        {
          std::vector<double> l(n), d(n), up(n), r(n);
          for (unsigned int i = 0; i < n; ++i)
            {
              l[i]  = lower[i * batch + b];
              d[i]  = diag[i * batch + b];
              up[i] = upper[i * batch + b];
              r[i]  = expected[i * batch + b];
            }
          if (periodic)
            single.solve_periodic(l.data(), d.data(), up.data(), r.data(), n);
          else
            single.solve(l.data(), d.data(), up.data(), r.data(), n);
          for (unsigned int i = 0; i < n; ++i)
            expected[i * batch + b] = r[i];
        }
      if (periodic)
        batched.solve_periodic_batch(
          lower.data(), diag.data(), upper.data(), x.data(), n, batch);
      else
        batched.solve_batch(
          lower.data(), diag.data(), upper.data(), x.data(), n, batch);
      for (unsigned int q = 0; q < n * batch; ++q)
        EXPECT_NEAR(x[q], expected[q], 1e-14)
          << (periodic ? "periodic" : "plain");
    }
}
