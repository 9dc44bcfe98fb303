// The line solves of the ADI sweeps and the spectral pressure solves
// (TridiagonalFactors) against dense LU on random diagonally dominant
// systems: Thomas and cyclic (Sherman-Morrison), one set of factors per
// line or one for all lines, factorized once and applied to several
// right-hand sides.
#include <capsule/fluid/tridiagonal_factors.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <vector>

using Capsule::TridiagonalFactors;

namespace
{
  /** The dense matrix of line @p b of @p lines interleaved systems. */
  Eigen::MatrixXd
  dense(const std::vector<double> &lower,
        const std::vector<double> &diag,
        const std::vector<double> &upper,
        const unsigned int         m,
        const std::size_t          lines,
        const std::size_t          b,
        const bool                 periodic)
  {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    for (unsigned int i = 0; i < m; ++i)
      {
        const std::size_t e = i * lines + b;
        A(i, i) += diag[e];
        if (i > 0)
          A(i, i - 1) += lower[e];
        else if (periodic)
          A(0, m - 1) += lower[e];
        if (i + 1 < m)
          A(i, i + 1) += upper[e];
        else if (periodic)
          A(m - 1, 0) += upper[e];
      }
    return A;
  }

  /** @p lines systems of @p m rows, each with its own factors, two
   * right-hand sides after one factorization. */
  void
  check_per_line(const bool         periodic,
                 const unsigned int m,
                 const std::size_t  lines,
                 std::mt19937      &rng)
  {
    std::uniform_real_distribution<double> u(-1., 1.);
    const std::size_t                      n = std::size_t(m) * lines;
    std::vector<double>                    lower(n), diag(n), upper(n);
    for (std::size_t e = 0; e < n; ++e)
      {
        lower[e] = u(rng);
        upper[e] = u(rng);
        diag[e]  = 2.5 + u(rng);
      }
    TridiagonalFactors lu;
    lu.reinit(m, lines, periodic, lines);
    std::copy(lower.begin(), lower.end(), lu.lower());
    std::copy(diag.begin(), diag.end(), lu.diagonal());
    std::copy(upper.begin(), upper.end(), lu.upper());
    lu.factorize();
    for (unsigned int repeat = 0; repeat < 2; ++repeat)
      {
        std::vector<double> x(n);
        for (auto &v : x)
          v = u(rng);
        const std::vector<double> b = x;
        lu.solve(x.data(), lines, lines);
        for (std::size_t line = 0; line < lines; ++line)
          {
            Eigen::VectorXd rhs(m);
            for (unsigned int i = 0; i < m; ++i)
              rhs[i] = b[i * lines + line];
            const Eigen::VectorXd exact =
              dense(lower, diag, upper, m, lines, line, periodic)
                .partialPivLu()
                .solve(rhs);
            for (unsigned int i = 0; i < m; ++i)
              EXPECT_NEAR(x[i * lines + line],
                          exact[i],
                          1e-13 * (1. + exact.cwiseAbs().maxCoeff()))
                << (periodic ? "periodic" : "plain") << " m = " << m
                << " line " << line << " row " << i;
          }
      }
  }
} // namespace

TEST(TridiagonalFactors, EachLineMatchesDenseSolve)
{
  std::mt19937 rng(7);
  for (const unsigned int m : {1u, 2u, 5u, 48u, 96u})
    for (const std::size_t lines : {1u, 3u, 8u})
      check_per_line(false, m, lines, rng);
}

TEST(TridiagonalFactors, CyclicLinesMatchDenseSolve)
{
  std::mt19937 rng(11);
  for (const unsigned int m : {2u, 3u, 4u, 17u, 96u})
    for (const std::size_t lines : {1u, 3u, 8u})
      check_per_line(true, m, lines, rng);
}

TEST(TridiagonalFactors, OneLinesFactorsServeStridedSystems)
{
  // One set of factors for 5 systems interleaved with stride 7: entries 5
  // and 6 of every row are left untouched.
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  const unsigned int                     m = 13;
  const std::size_t                      stride = 7, count = 5;
  for (const bool periodic : {false, true})
    {
      std::vector<double> lower(m), diag(m), upper(m);
      for (unsigned int i = 0; i < m; ++i)
        {
          lower[i] = u(rng);
          upper[i] = u(rng);
          diag[i]  = 2.5 + u(rng);
        }
      TridiagonalFactors lu;
      lu.reinit(m, 1, periodic, count);
      std::copy(lower.begin(), lower.end(), lu.lower());
      std::copy(diag.begin(), diag.end(), lu.diagonal());
      std::copy(upper.begin(), upper.end(), lu.upper());
      lu.factorize();
      std::vector<double> x(m * stride);
      for (auto &v : x)
        v = u(rng);
      const std::vector<double> b = x;
      lu.solve(x.data(), stride, count);
      const auto A = dense(lower, diag, upper, m, 1, 0, periodic);
      for (std::size_t system = 0; system < stride; ++system)
        {
          Eigen::VectorXd rhs(m);
          for (unsigned int i = 0; i < m; ++i)
            rhs[i] = b[i * stride + system];
          const Eigen::VectorXd exact =
            system < count ? Eigen::VectorXd(A.partialPivLu().solve(rhs)) :
                             rhs;
          for (unsigned int i = 0; i < m; ++i)
            EXPECT_NEAR(x[i * stride + system], exact[i], 1e-13)
              << (periodic ? "periodic" : "plain") << " system " << system;
        }
    }
}

TEST(TridiagonalFactors, PeriodicConstantLineIsExact)
{
  // (1/dt) u - (u_{i-1} - 2u_i + u_{i+1})/h^2 = u/dt for constant u: the
  // second difference of a constant on a periodic line is zero.
  const unsigned int m  = 32;
  const double       dt = 0.1, h2 = 0.01;
  TridiagonalFactors lu;
  lu.reinit(m, 1, true, 1);
  for (unsigned int i = 0; i < m; ++i)
    {
      lu.lower()[i]    = -1. / h2;
      lu.upper()[i]    = -1. / h2;
      lu.diagonal()[i] = 1. / dt + 2. / h2;
    }
  lu.factorize();
  std::vector<double> x(m, 3. / dt);
  lu.solve(x.data(), 1, 1);
  for (const double v : x)
    EXPECT_NEAR(v, 3., 1e-13);
}
