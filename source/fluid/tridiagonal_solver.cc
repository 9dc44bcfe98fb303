#include <capsule/fluid/tridiagonal_solver.h>

#include <cassert>

namespace Capsule
{
  TridiagonalSolver::TridiagonalSolver(const unsigned int max_size)
    : c_prime(max_size)
    , modified_diag(max_size)
    , correction(max_size)
  {}



  void
  TridiagonalSolver::solve(const double      *lower,
                           const double      *diag,
                           const double      *upper,
                           double            *x,
                           const unsigned int n)
  {
    assert(n <= c_prime.size());
    double denominator = diag[0];
    c_prime[0]         = upper[0] / denominator;
    x[0] /= denominator;
    for (unsigned int i = 1; i < n; ++i)
      {
        denominator = diag[i] - lower[i] * c_prime[i - 1];
        c_prime[i]  = upper[i] / denominator;
        x[i]        = (x[i] - lower[i] * x[i - 1]) / denominator;
      }
    for (unsigned int i = n - 1; i-- > 0;)
      x[i] -= c_prime[i] * x[i + 1];
  }



  void
  TridiagonalSolver::solve_periodic(const double      *lower,
                                    const double      *diag,
                                    const double      *upper,
                                    double            *x,
                                    const unsigned int n)
  {
    assert(n >= 3 && n <= c_prime.size());
    // A = T + u v^T with u = (gamma, 0, ..., 0, alpha) and
    // v = (1, 0, ..., 0, beta/gamma); T is tridiagonal.
    const double alpha = upper[n - 1]; // row n-1, column 0
    const double beta  = lower[0];     // row 0, column n-1
    const double gamma = -diag[0];
    for (unsigned int i = 0; i < n; ++i)
      modified_diag[i] = diag[i];
    modified_diag[0] -= gamma;
    modified_diag[n - 1] -= alpha * beta / gamma;

    solve(lower, modified_diag.data(), upper, x, n);
    for (unsigned int i = 0; i < n; ++i)
      correction[i] = 0.;
    correction[0]     = gamma;
    correction[n - 1] = alpha;
    solve(lower, modified_diag.data(), upper, correction.data(), n);

    const double factor =
      (x[0] + beta * x[n - 1] / gamma) /
      (1. + correction[0] + beta * correction[n - 1] / gamma);
    for (unsigned int i = 0; i < n; ++i)
      x[i] -= factor * correction[i];
  }
} // namespace Capsule
