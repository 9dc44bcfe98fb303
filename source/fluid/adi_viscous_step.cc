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

    /** The lines of direction d: points n, unknowns m (from point first),
     * lines per block nb, the stride between rows. */
    struct Lines
    {
      Lines(const LatticeLayout &layout, const unsigned int d)
        : n(layout.n_points(d))
        , m(n_unknowns(layout, d))
        , nb(block_shape(layout, d)[0])
        , stride(layout.stride(d))
        , periodic(layout.is_periodic(d))
        , first(periodic ? 0 : 1)
      {}

      const unsigned int n, m;
      const std::size_t  nb, stride;
      const bool         periodic;
      const unsigned int first;
    };
  } // namespace



  AdiViscousStep::AdiViscousStep(const LatticeLayout &layout)
    : layout(layout)
  {
    std::size_t largest = 0;
    for (unsigned int d = 0; d < 3; ++d)
      {
        const auto        shape = block_shape(layout, d);
        const std::size_t lines = shape[0] * shape[1];
        largest = std::max(largest, shape[0] * layout.n_points(d));
        for (const bool own : {false, true})
          {
            Factors &f = factors[2 * d + own];
            f.blocks.resize(shape[1]);
            for (auto &block : f.blocks)
              block.reinit(n_unknowns(layout, d),
                           shape[0],
                           layout.is_periodic(d),
                           shape[0]);
            f.lower_first.assign(lines, 0.);
            f.upper_last.assign(lines, 0.);
            f.ready.assign(shape[1], 0);
          }
      }
    block_x.resize(largest);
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
    Factors            &f = factors[2 * d + own];
    TridiagonalFactors &lu = f.blocks[block.id];
    const auto [n, m, nb, stride, periodic, first] = Lines(layout, d);
    const double factor =
      (own ? 2. : 1.) / (layout.spacing(d) * layout.spacing(d));
    const std::size_t line  = block.id * nb; // the block's first line
    double *const     lower = lu.lower();
    double *const     diag  = lu.diagonal();
    double *const     upper = lu.upper();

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
      {
        f.lower_first[line + b] = lower[b];
        f.upper_last[line + b]  = upper[last + b];
      }
    lu.factorize();
  }



  void
  AdiViscousStep::solve(const unsigned int d,
                        const bool         own,
                        const Block       &block,
                        double            *u)
  {
    const Factors &f = factors[2 * d + own];
    const auto [n, m, nb, stride, periodic, first] = Lines(layout, d);
    const std::size_t line = block.id * nb;
    double *const      x        = block_x.data();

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
          x[b] -= f.lower_first[line + b] * u[block.base + b];
          x[last + b] -=
            f.upper_last[line + b] * u[block.base + stride * (n - 1) + b];
        }
    f.blocks[block.id].solve(x, nb, nb);
    for (unsigned int r = 0; r < m; ++r)
      {
        const std::size_t row = block.base + stride * (first + r);
        for (std::size_t b = 0; b < nb; ++b)
          u[row + b] = x[r * nb + b];
      }
  }
} // namespace Capsule
