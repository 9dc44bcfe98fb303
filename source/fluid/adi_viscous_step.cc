#include <capsule/fluid/adi_viscous_step.h>

#include <algorithm>
#include <cassert>

namespace Capsule
{
  namespace
  {
    /** Unknowns along direction d: all n points if periodic, else the
     * interior 1..n-2. */
    unsigned int
    n_unknowns(const LatticeLayout &layout, const unsigned int d)
    {
      return layout.is_periodic(d) ? layout.n_points(d) :
                                     layout.n_points(d) - 2;
    }

    /** Lines per block and blocks along direction d. */
    std::array<std::size_t, 2>
    block_shape(const LatticeLayout &layout, const unsigned int d)
    {
      if (d == 0)
        return {{1, std::size_t(layout.n_points(1)) * layout.n_points(2)}};
      return {{layout.n_points(0), layout.n_points(3 - d)}};
    }
  } // namespace



  AdiViscousStep::AdiViscousStep(const LatticeLayout &layout)
    : layout(layout)
  {
    std::size_t largest = 0;
    for (unsigned int d = 0; d < 3; ++d)
      {
        const auto        shape = block_shape(layout, d);
        const std::size_t lines = shape[0] * shape[1];
        const std::size_t size  = lines * n_unknowns(layout, d);
        largest = std::max(largest, shape[0] * layout.n_points(d));
        for (const bool own : {false, true})
          {
            Factors &f = factors[2 * d + own];
            for (auto *v :
                 {&f.lower, &f.inverse_diagonal, &f.c_prime, &f.correction})
              v->assign(size, 0.);
            for (auto *v : {&f.upper_last, &f.ratio, &f.inverse_denominator})
              v->assign(lines, 0.);
            f.ready.assign(shape[1], 0);
          }
      }
    block_x.resize(largest);
    block_c.resize(layout.n_points(0));
  }



  void
  AdiViscousStep::set_material(const double  dt,
                               const double *rho,
                               const double *mu)
  {
    inv_dt    = 1. / dt;
    density   = rho;
    viscosity = mu;
    for (auto &f : factors)
      std::fill(f.ready.begin(), f.ready.end(), 0);
    const std::size_t n = layout.size();
    uniform =
      std::all_of(rho, rho + n, [&](double v) { return v == rho[0]; }) &&
      std::all_of(mu, mu + n, [&](double v) { return v == mu[0]; });
  }



  void
  AdiViscousStep::apply(const unsigned int component, double *u)
  {
    for (const unsigned int d : {2u, 1u, 0u})
      {
        const unsigned int slab = d == 0 ? 1 : 3 - d;
        sweep(d, component, u, slab, 0, layout.n_points(slab));
      }
  }



  void
  AdiViscousStep::sweep(const unsigned int direction,
                        const unsigned int component,
                        double            *u,
                        const unsigned int slab_direction,
                        const unsigned int slab_begin,
                        const unsigned int slab_end)
  {
    assert(density && viscosity);
    const unsigned int          d   = direction;
    const bool                  own = component == d;
    Factors                    &f   = factors[2 * d + own];
    std::array<unsigned int, 3> lo  = {{0, 0, 0}}, hi;
    for (unsigned int c = 0; c < 3; ++c)
      hi[c] = layout.n_points(c);
    lo[slab_direction] = slab_begin;
    hi[slab_direction] = slab_end;
    assert(d == 0 || slab_direction != 0);

    const auto run = [&](const Block &block) {
      // Uniform fields: every line has the factors of block 0.
      const std::size_t id = uniform ? 0 : block.id;
      if (!f.ready[id])
        {
          factorize(d, own, {block.base, id});
          f.ready[id] = 1;
        }
      solve(d, own, {block.base, id}, u);
    };
    if (d == 0)
      for (unsigned int k = lo[2]; k < hi[2]; ++k)
        for (unsigned int j = lo[1]; j < hi[1]; ++j)
          run({layout.index(0, j, k), std::size_t(k) * layout.n_points(1) + j});
    else
      {
        const unsigned int g = 3 - d; // the block's coordinate, z or y
        for (unsigned int pg = lo[g]; pg < hi[g]; ++pg)
          run({pg * layout.stride(g), pg});
      }
  }



  void
  AdiViscousStep::factorize(const unsigned int d,
                            const bool         own,
                            const Block       &block)
  {
    Factors           &f        = factors[2 * d + own];
    const unsigned int n        = layout.n_points(d);
    const unsigned int m        = n_unknowns(layout, d);
    const std::size_t  nb       = block_shape(layout, d)[0];
    const std::size_t  stride   = layout.stride(d);
    const bool         periodic = layout.is_periodic(d);
    const unsigned int first    = periodic ? 0 : 1;
    const double       factor =
      (own ? 2. : 1.) / (layout.spacing(d) * layout.spacing(d));
    const std::size_t s     = block.id * m * nb; // the block's factors
    const std::size_t line  = block.id * nb;     // its first line
    double *const     lower = f.lower.data() + s;
    // The diagonal and upper entries first, overwritten by the factors.
    double *const diag  = f.inverse_diagonal.data() + s;
    double *const upper = f.c_prime.data() + s;
    double *const z     = f.correction.data() + s;

    for (unsigned int r = 0; r < m; ++r)
      {
        const unsigned int i   = first + r;
        const unsigned int im  = i == 0 ? n - 1 : i - 1;
        const unsigned int ip  = i + 1 == n ? 0 : i + 1;
        const std::size_t  row = block.base + stride * i;
        const std::size_t  rm  = block.base + stride * im;
        const std::size_t  rp  = block.base + stride * ip;
        for (std::size_t b = 0; b < nb; ++b)
          {
            const double mu_i = viscosity[row + b];
            const double a_lo = 0.5 * (mu_i + viscosity[rm + b]) * factor;
            const double a_hi = 0.5 * (mu_i + viscosity[rp + b]) * factor;
            lower[r * nb + b] = -a_lo;
            upper[r * nb + b] = -a_hi;
            diag[r * nb + b]  = density[row + b] * inv_dt + a_lo + a_hi;
          }
      }
    const std::size_t last = std::size_t(m - 1) * nb;
    for (std::size_t b = 0; b < nb; ++b)
      if (periodic)
        {
          // A = T + u v^T, u = (gamma, 0, ..., alpha), v = (1, ...,
          // beta/gamma).
          const double alpha = upper[last + b], beta = lower[b];
          const double gamma = -diag[b];
          diag[b] -= gamma;
          diag[last + b] -= alpha * beta / gamma;
          f.ratio[line + b] = beta / gamma;
          for (unsigned int r = 0; r < m; ++r)
            z[r * nb + b] = 0.;
          z[b]        = gamma;
          z[last + b] = alpha;
        }
      else
        f.upper_last[line + b] = upper[last + b];

    // LU of T: inverse pivots and c' = upper / pivot, in place.
    for (std::size_t b = 0; b < nb; ++b)
      {
        diag[b]  = 1. / diag[b];
        upper[b] = upper[b] * diag[b];
      }
    for (unsigned int r = 1; r < m; ++r)
      for (std::size_t b = 0; b < nb; ++b)
        {
          const std::size_t o = r * nb + b;
          diag[o]             = 1. / (diag[o] - lower[o] * upper[o - nb]);
          upper[o]            = upper[o] * diag[o];
        }
    if (!periodic)
      return;
    // z = T^-1 u and the denominator 1 + v . z of the correction.
    substitute(lower, diag, upper, m, nb, z);
    for (std::size_t b = 0; b < nb; ++b)
      f.inverse_denominator[line + b] =
        1. / (1. + z[b] + f.ratio[line + b] * z[last + b]);
  }



  void
  AdiViscousStep::substitute(const double      *lower,
                             const double      *pivot,
                             const double      *c_prime,
                             const unsigned int m,
                             const std::size_t  nb,
                             double            *x)
  {
    for (std::size_t b = 0; b < nb; ++b)
      x[b] *= pivot[b];
    for (unsigned int r = 1; r < m; ++r)
      for (std::size_t b = 0; b < nb; ++b)
        {
          const std::size_t o = r * nb + b;
          x[o]                = (x[o] - lower[o] * x[o - nb]) * pivot[o];
        }
    for (unsigned int r = m - 1; r-- > 0;)
      for (std::size_t b = 0; b < nb; ++b)
        x[r * nb + b] -= c_prime[r * nb + b] * x[(r + 1) * nb + b];
  }



  void
  AdiViscousStep::solve(const unsigned int d,
                        const bool         own,
                        const Block       &block,
                        double            *u)
  {
    const Factors      &f        = factors[2 * d + own];
    const unsigned int  n        = layout.n_points(d);
    const unsigned int  m        = n_unknowns(layout, d);
    const std::size_t   nb       = block_shape(layout, d)[0];
    const std::size_t   stride   = layout.stride(d);
    const bool          periodic = layout.is_periodic(d);
    const unsigned int  first    = periodic ? 0 : 1;
    const std::size_t   s        = block.id * m * nb;
    const std::size_t   line     = block.id * nb;
    const double *const lower    = f.lower.data() + s;
    const double *const pivot    = f.inverse_diagonal.data() + s;
    const double *const cp       = f.c_prime.data() + s;
    double *const       x        = block_x.data();

    // Uniform density: one mass factor, one array less to stream.
    const double mass = density[0] * inv_dt;
    for (unsigned int r = 0; r < m; ++r)
      {
        const std::size_t row = block.base + stride * (first + r);
        if (uniform)
          for (std::size_t b = 0; b < nb; ++b)
            x[r * nb + b] = mass * u[row + b];
        else
          for (std::size_t b = 0; b < nb; ++b)
            x[r * nb + b] = density[row + b] * inv_dt * u[row + b];
      }
    const std::size_t last = std::size_t(m - 1) * nb;
    if (!periodic)
      // Wall values are known: move them to the right-hand side.
      for (std::size_t b = 0; b < nb; ++b)
        {
          x[b] -= lower[b] * u[block.base + b];
          x[last + b] -=
            f.upper_last[line + b] * u[block.base + stride * (n - 1) + b];
        }
    substitute(lower, pivot, cp, m, nb, x);
    if (periodic)
      {
        const double *const z = f.correction.data() + s;
        double *const       c = block_c.data();
        for (std::size_t b = 0; b < nb; ++b)
          c[b] = (x[b] + f.ratio[line + b] * x[last + b]) *
                 f.inverse_denominator[line + b];
        for (unsigned int r = 0; r < m; ++r)
          for (std::size_t b = 0; b < nb; ++b)
            x[r * nb + b] -= c[b] * z[r * nb + b];
      }
    for (unsigned int r = 0; r < m; ++r)
      {
        const std::size_t row = block.base + stride * (first + r);
        for (std::size_t b = 0; b < nb; ++b)
          u[row + b] = x[r * nb + b];
      }
  }
} // namespace Capsule
