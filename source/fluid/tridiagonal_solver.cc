#include <capsule/fluid/tridiagonal_solver.h>

#include <cassert>

namespace Capsule
{
  TridiagonalSolver::TridiagonalSolver(const std::size_t max_size)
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



  void
  TridiagonalSolver::solve_batch(const double      *lower,
                                 const double      *diag,
                                 const double      *upper,
                                 double            *x,
                                 const unsigned int n,
                                 const unsigned int batch)
  {
    assert(std::size_t(n) * batch <= c_prime.size());
    double *cp = c_prime.data();
    for (unsigned int b = 0; b < batch; ++b)
      {
        cp[b] = upper[b] / diag[b];
        x[b] /= diag[b];
      }
    for (unsigned int r = 1; r < n; ++r)
      {
        const std::size_t o = std::size_t(r) * batch, q = o - batch;
        for (unsigned int b = 0; b < batch; ++b)
          {
            const double denominator = diag[o + b] - lower[o + b] * cp[q + b];
            cp[o + b]                = upper[o + b] / denominator;
            x[o + b] = (x[o + b] - lower[o + b] * x[q + b]) / denominator;
          }
      }
    for (unsigned int r = n - 1; r-- > 0;)
      {
        const std::size_t o = std::size_t(r) * batch, q = o + batch;
        for (unsigned int b = 0; b < batch; ++b)
          x[o + b] -= cp[o + b] * x[q + b];
      }
  }



  void
  TridiagonalSolver::solve_periodic_batch(const double      *lower,
                                          const double      *diag,
                                          const double      *upper,
                                          double            *x,
                                          const unsigned int n,
                                          const unsigned int batch)
  {
    assert(n >= 3 && std::size_t(n) * batch <= c_prime.size());
    // As solve_periodic(), for every system of the batch.
    const std::size_t last = std::size_t(n - 1) * batch;
    std::copy(diag, diag + std::size_t(n) * batch, modified_diag.begin());
    std::fill(correction.begin(),
              correction.begin() + std::size_t(n) * batch,
              0.);
    for (unsigned int b = 0; b < batch; ++b)
      {
        const double alpha = upper[last + b], beta = lower[b], gamma = -diag[b];
        modified_diag[b] -= gamma;
        modified_diag[last + b] -= alpha * beta / gamma;
        correction[b]        = gamma;
        correction[last + b] = alpha;
      }
    solve_batch(lower, modified_diag.data(), upper, x, n, batch);
    solve_batch(
      lower, modified_diag.data(), upper, correction.data(), n, batch);
    for (unsigned int b = 0; b < batch; ++b)
      {
        const double beta = lower[b], gamma = -diag[b];
        const double factor =
          (x[b] + beta * x[last + b] / gamma) /
          (1. + correction[b] + beta * correction[last + b] / gamma);
        for (unsigned int r = 0; r < n; ++r)
          x[std::size_t(r) * batch + b] -=
            factor * correction[std::size_t(r) * batch + b];
      }
  }
} // namespace Capsule
