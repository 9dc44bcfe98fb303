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
      sweep(d, component, dt, rho, mu, u);
  }



  void
  AdiViscousStep::sweep(const unsigned int direction,
                        const unsigned int component,
                        const double       dt,
                        const double      *rho,
                        const double      *mu,
                        double            *u)
  {
    const unsigned int d = direction;
    const unsigned int e = (d + 1) % 3, f = (d + 2) % 3;
    const unsigned int n        = layout.n_points(d);
    const std::size_t  stride   = layout.stride(d);
    const bool         periodic = layout.is_periodic(d);
    const double       factor =
      (component == d ? 2. : 1.) / (layout.spacing(d) * layout.spacing(d));
    // Unknowns along the line: all n points if periodic, else 1..n-2.
    const unsigned int first = periodic ? 0 : 1;
    const unsigned int m     = periodic ? n : n - 2;

    std::array<unsigned int, 3> p;
    for (unsigned int b = 0; b < layout.n_points(f); ++b)
      for (unsigned int a = 0; a < layout.n_points(e); ++a)
        {
          p[d]                    = 0;
          p[e]                    = a;
          p[f]                    = b;
          const std::size_t start = layout.index(p[0], p[1], p[2]);
          const auto        at    = [&](const unsigned int i) {
            return start + stride * ((i + n) % n);
          };
          for (unsigned int r = 0; r < m; ++r)
            {
              const unsigned int i = first + r;
              const double       a_lo =
                0.5 * (mu[at(i)] + mu[at(i + n - 1)]) * factor;
              const double a_hi = 0.5 * (mu[at(i)] + mu[at(i + 1)]) * factor;
              const double mass = rho[at(i)] / dt;
              lower[r]          = -a_lo;
              upper[r]          = -a_hi;
              diag[r]           = mass + a_lo + a_hi;
              line[r]           = mass * u[at(i)];
            }
          if (periodic)
            solver.solve_periodic(
              lower.data(), diag.data(), upper.data(), line.data(), m);
          else
            {
              // Wall values are known: move them to the right-hand side.
              line[0] -= lower[0] * u[at(0)];
              line[m - 1] -= upper[m - 1] * u[at(n - 1)];
              solver.solve(
                lower.data(), diag.data(), upper.data(), line.data(), m);
            }
          for (unsigned int r = 0; r < m; ++r)
            u[at(first + r)] = line[r];
        }
  }
} // namespace Capsule
