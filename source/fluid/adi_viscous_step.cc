#include <capsule/fluid/adi_viscous_step.h>

#include <algorithm>

namespace Capsule
{
  namespace
  {
    unsigned int
    longest_line(const LatticeLayout &layout)
    {
      return std::max(
        {layout.n_points(0), layout.n_points(1), layout.n_points(2)});
    }
  } // namespace



  AdiViscousStep::AdiViscousStep(const LatticeLayout &layout)
    : layout(layout)
    , solver(std::size_t(longest_line(layout)) * layout.n_points(0))
    , lower(longest_line(layout))
    , diag(longest_line(layout))
    , upper(longest_line(layout))
    , line(longest_line(layout))
    , batch_lower(std::size_t(longest_line(layout)) * layout.n_points(0))
    , batch_diag(batch_lower.size())
    , batch_upper(batch_lower.size())
    , batch_x(batch_lower.size())
  {}



  void
  AdiViscousStep::apply(const unsigned int component,
                        const double       dt,
                        const double      *rho,
                        const double      *mu,
                        double            *u)
  {
    for (const unsigned int d : {2u, 1u, 0u})
      {
        const unsigned int slab = (d + 1) % 3;
        sweep(d, component, dt, rho, mu, u, slab, 0, layout.n_points(slab));
      }
  }



  void
  AdiViscousStep::sweep(const unsigned int direction,
                        const unsigned int component,
                        const double       dt,
                        const double      *rho,
                        const double      *mu,
                        double            *u,
                        const unsigned int slab_direction,
                        const unsigned int slab_begin,
                        const unsigned int slab_end)
  {
    const unsigned int d = direction;
    const unsigned int e = (d + 1) % 3, f = (d + 2) % 3;
    const unsigned int n        = layout.n_points(d);
    const std::size_t  stride   = layout.stride(d);
    const bool         periodic = layout.is_periodic(d);
    const double       factor =
      (component == d ? 2. : 1.) / (layout.spacing(d) * layout.spacing(d));
    // Unknowns along the line: all n points if periodic, else 1..n-2.
    const unsigned int first  = periodic ? 0 : 1;
    const unsigned int m      = periodic ? n : n - 2;
    const double       inv_dt = 1. / dt;

    std::array<unsigned int, 3> lo = {{0, 0, 0}}, hi;
    for (unsigned int c = 0; c < 3; ++c)
      hi[c] = layout.n_points(c);
    lo[slab_direction] = slab_begin;
    hi[slab_direction] = slab_end;

    if (d != 0)
      {
        // Lines along y or z are strided: solve a whole x-row of them at
        // once so that the inner loops run along contiguous x.
        const unsigned int g  = 3 - d; // the remaining direction, 2 or 1
        const unsigned int nb = hi[0] - lo[0];
        for (unsigned int pg = lo[g]; pg < hi[g]; ++pg)
          {
            const std::size_t base = pg * layout.stride(g) + lo[0];
            for (unsigned int r = 0; r < m; ++r)
              {
                const unsigned int i     = first + r;
                const unsigned int im    = i == 0 ? n - 1 : i - 1;
                const unsigned int ip    = i + 1 == n ? 0 : i + 1;
                const std::size_t  row   = base + stride * i;
                const std::size_t  row_m = base + stride * im;
                const std::size_t  row_p = base + stride * ip;
                const std::size_t  o     = std::size_t(r) * nb;
                for (unsigned int b = 0; b < nb; ++b)
                  {
                    const double mu_i  = mu[row + b];
                    const double a_lo  = 0.5 * (mu_i + mu[row_m + b]) * factor;
                    const double a_hi  = 0.5 * (mu_i + mu[row_p + b]) * factor;
                    const double mass  = rho[row + b] * inv_dt;
                    batch_lower[o + b] = -a_lo;
                    batch_upper[o + b] = -a_hi;
                    batch_diag[o + b]  = mass + a_lo + a_hi;
                    batch_x[o + b]     = mass * u[row + b];
                  }
              }
            if (periodic)
              solver.solve_periodic_batch(batch_lower.data(),
                                          batch_diag.data(),
                                          batch_upper.data(),
                                          batch_x.data(),
                                          m,
                                          nb);
            else
              {
                const std::size_t last = std::size_t(m - 1) * nb;
                for (unsigned int b = 0; b < nb; ++b)
                  {
                    batch_x[b] -= batch_lower[b] * u[base + b];
                    batch_x[last + b] -=
                      batch_upper[last + b] * u[base + stride * (n - 1) + b];
                  }
                solver.solve_batch(batch_lower.data(),
                                   batch_diag.data(),
                                   batch_upper.data(),
                                   batch_x.data(),
                                   m,
                                   nb);
              }
            for (unsigned int r = 0; r < m; ++r)
              {
                const std::size_t row = base + stride * (first + r);
                const std::size_t o   = std::size_t(r) * nb;
                for (unsigned int b = 0; b < nb; ++b)
                  u[row + b] = batch_x[o + b];
              }
          }
        return;
      }

    std::array<unsigned int, 3> p;
    p[d] = 0;
    for (p[f] = lo[f]; p[f] < hi[f]; ++p[f])
      for (p[e] = lo[e]; p[e] < hi[e]; ++p[e])
        {
          const std::size_t start    = layout.index(p[0], p[1], p[2]);
          const double     *mu_line  = mu + start;
          const double     *rho_line = rho + start;
          double           *u_line   = u + start;
          for (unsigned int r = 0; r < m; ++r)
            {
              const unsigned int i    = first + r;
              const unsigned int im   = i == 0 ? n - 1 : i - 1;
              const unsigned int ip   = i + 1 == n ? 0 : i + 1;
              const double       mu_i = mu_line[stride * i];
              const double a_lo = 0.5 * (mu_i + mu_line[stride * im]) * factor;
              const double a_hi = 0.5 * (mu_i + mu_line[stride * ip]) * factor;
              const double mass = rho_line[stride * i] * inv_dt;
              lower[r]          = -a_lo;
              upper[r]          = -a_hi;
              diag[r]           = mass + a_lo + a_hi;
              line[r]           = mass * u_line[stride * i];
            }
          if (periodic)
            solver.solve_periodic(
              lower.data(), diag.data(), upper.data(), line.data(), m);
          else
            {
              // Wall values are known: move them to the right-hand side.
              line[0] -= lower[0] * u_line[0];
              line[m - 1] -= upper[m - 1] * u_line[stride * (n - 1)];
              solver.solve(
                lower.data(), diag.data(), upper.data(), line.data(), m);
            }
          for (unsigned int r = 0; r < m; ++r)
            u_line[stride * (first + r)] = line[r];
        }
  }
} // namespace Capsule
