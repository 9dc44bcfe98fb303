#include <capsule/fluid/tridiagonal_factors.h>

#include <cassert>

namespace Capsule
{
  void
  TridiagonalFactors::reinit(const unsigned int n_rows,
                             const std::size_t  n_lines,
                             const bool         is_periodic,
                             const std::size_t  max_systems)
  {
    // A cyclic line of one row has no Sherman-Morrison split.
    assert(!is_periodic || n_rows >= 2);
    m        = n_rows;
    nb       = n_lines;
    periodic = is_periodic;
    // resize, not assign: factorize() sets every entry, and a re-used
    // object of no larger size allocates nothing.
    for (auto *v : {&lower_entries, &pivot, &c_prime})
      v->resize(std::size_t(m) * nb);
    correction.resize(periodic ? std::size_t(m) * nb : 0);
    ratio.resize(periodic ? nb : 0);
    inverse_denominator.resize(periodic ? nb : 0);
    factor.resize(periodic ? max_systems : 0);
  }



  void
  TridiagonalFactors::reserve(const std::size_t max_entries,
                              const std::size_t max_lines)
  {
    for (auto *v : {&lower_entries, &pivot, &c_prime, &correction})
      v->reserve(max_entries);
    for (auto *v : {&ratio, &inverse_denominator, &factor})
      v->reserve(max_lines);
  }



  double *
  TridiagonalFactors::lower()
  {
    return lower_entries.data();
  }



  double *
  TridiagonalFactors::diagonal()
  {
    return pivot.data();
  }



  double *
  TridiagonalFactors::upper()
  {
    return c_prime.data();
  }



  void
  TridiagonalFactors::factorize()
  {
    if (m == 0)
      return;
    double *const     diag = pivot.data(), *const up = c_prime.data();
    const double     *low  = lower_entries.data();
    const std::size_t last = std::size_t(m - 1) * nb;
    if (periodic)
      for (std::size_t b = 0; b < nb; ++b)
        {
          const double alpha = up[last + b], beta = low[b];
          const double gamma = -diag[b];
          diag[b] -= gamma;
          diag[last + b] -= alpha * beta / gamma;
          ratio[b] = beta / gamma;
          for (unsigned int r = 0; r < m; ++r)
            correction[r * nb + b] = 0.;
          correction[b]        = gamma;
          correction[last + b] = alpha;
        }
    for (std::size_t b = 0; b < nb; ++b)
      {
        diag[b] = 1. / diag[b];
        up[b]   = up[b] * diag[b];
      }
    for (unsigned int r = 1; r < m; ++r)
      for (std::size_t b = 0; b < nb; ++b)
        {
          const std::size_t o = r * nb + b;
          diag[o]             = 1. / (diag[o] - low[o] * up[o - nb]);
          up[o]               = up[o] * diag[o];
        }
    if (!periodic)
      return;
    // T^-1 u, then 1 / (1 + v . T^-1 u).
    if (nb == 1)
      substitute<true>(correction.data(), nb, nb, false);
    else
      substitute<false>(correction.data(), nb, nb, false);
    for (std::size_t b = 0; b < nb; ++b)
      inverse_denominator[b] =
        1. / (1. + correction[b] + ratio[b] * correction[last + b]);
  }



  void
  TridiagonalFactors::solve(double           *x,
                            const std::size_t stride,
                            const std::size_t count) const
  {
    if (m == 0)
      return;
    if (nb == 1)
      substitute<true>(x, stride, count, periodic);
    else
      {
        assert(count == nb);
        substitute<false>(x, stride, count, periodic);
      }
  }



  template <bool shared>
  void
  TridiagonalFactors::substitute(double           *x,
                                 const std::size_t stride,
                                 const std::size_t count,
                                 const bool        cyclic) const
  {
    // Entry (r, b) of the factors.
    const auto at = [this](const unsigned int r, const std::size_t b) {
      return shared ? std::size_t(r) : r * nb + b;
    };
    for (std::size_t b = 0; b < count; ++b)
      x[b] *= pivot[at(0, b)];
    for (unsigned int r = 1; r < m; ++r)
      {
        double *row = x + r * stride, *previous = row - stride;
        for (std::size_t b = 0; b < count; ++b)
          row[b] =
            (row[b] - lower_entries[at(r, b)] * previous[b]) * pivot[at(r, b)];
      }
    for (unsigned int r = m - 1; r-- > 0;)
      {
        double *row = x + r * stride, *next = row + stride;
        for (std::size_t b = 0; b < count; ++b)
          row[b] -= c_prime[at(r, b)] * next[b];
      }
    if (!cyclic)
      return;
    assert(count <= factor.size());
    const double *last = x + std::size_t(m - 1) * stride;
    for (std::size_t b = 0; b < count; ++b)
      factor[b] = (x[b] + ratio[at(0, b)] * last[b]) *
                  inverse_denominator[at(0, b)];
    for (unsigned int r = 0; r < m; ++r)
      {
        double *row = x + r * stride;
        for (std::size_t b = 0; b < count; ++b)
          row[b] -= factor[b] * correction[at(r, b)];
      }
  }
} // namespace Capsule
