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
    , solver(longest_line(layout))
    , lower(longest_line(layout))
    , diag(longest_line(layout))
    , upper(longest_line(layout))
    , line(longest_line(layout))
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
