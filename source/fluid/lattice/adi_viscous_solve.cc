#include <capsule/fluid/lattice/adi_viscous_solve.h>

namespace Capsule
{
  AdiViscousSolve::AdiViscousSolve(const LatticeLayout &layout,
                                   LatticeSlabs        &slabs,
                                   const bool           delta_form)
    : adi(layout)
    , slabs(slabs)
    , delta_form(delta_form)
  {}



  void
  AdiViscousSolve::set_material(const double  dt,
                                const double *rho,
                                const double *mu)
  {
    adi.set_material(dt, rho, mu);
  }



  bool
  AdiViscousSolve::needs_explicit_double_derivatives() const
  {
    return delta_form;
  }



  void
  AdiViscousSolve::apply(std::array<std::vector<double>, 3>       &u_star,
                         const std::array<std::vector<double>, 3> &old)
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        double *const u = u_star[c].data();
        const auto   &v = old[c];
        if (delta_form)
          for (std::size_t p = 0; p < v.size(); ++p)
            u[p] -= v[p];
        adi.sweep(2, c, u, 1, slabs.j_begin, slabs.j_end);
        slabs.share_j_slab(u);
        adi.sweep(1, c, u, 2, slabs.k_begin, slabs.k_end);
        adi.sweep(0, c, u, 2, slabs.k_begin, slabs.k_end);
        slabs.share_k_slab(u);
        if (delta_form)
          for (std::size_t p = 0; p < v.size(); ++p)
            u[p] += v[p];
      }
  }
} // namespace Capsule
