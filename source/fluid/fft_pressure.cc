#include <capsule/base/input_error.h>
#include <capsule/fluid/fft_pressure.h>

#include <cmath>

namespace Capsule
{
  namespace
  {
    const LatticeLayout &
    periodic_in_z(const LatticeLayout &layout)
    {
      if (!layout.is_periodic(2))
        throw InputError("parameter <Pressure solver> in subsection <Fluid>: "
                         "the FFT solve needs a box periodic in z.");
      return layout;
    }

    /**
     * Row j of the y system of mode (kx, kz): a M_y + c K_y with a = s_x
     * m_z + m_x s_z and c = m_x m_z, from the eigenvalues of the 1D
     * operators in x and z, stiffness s and mass m (finite difference: s =
     * second difference, m = 1). Finite difference: M_y = I, K_y the second
     * difference with the wall rows of the dual half cells divided by their
     * volume, (2/h^2)(p_0 - p_1). Finite element: the 1D Q1 mass and
     * stiffness, natural (Neumann) at the walls. The singular mode
     * decouples row 0 (its off-diagonal entries dropped): solve() holds it
     * at zero, apply_inverse() keeps its diagonal.
     */
    std::array<double, 3>
    row(const LatticeLayout        &layout,
        const FftPressure::Operator op,
        const unsigned int          kx,
        const unsigned int          kz,
        const unsigned int          j)
    {
      const auto eigen = [&](const unsigned int d,
                             const unsigned int k) -> std::array<double, 2> {
        const double h = layout.spacing(d);
        const double c = std::cos(SpectralLines::angle(
          layout, SpectralLines::Centring::vertices, d, k));
        if (op == FftPressure::Operator::finite_difference)
          return {{2. / (h * h) * (1. - c), 1.}};
        return {{2. / h * (1. - c), h * (2. + c) / 3.}};
      };
      const auto         ex = eigen(0, kx), ez = eigen(2, kz);
      const double       hy         = layout.spacing(1);
      const bool         y_periodic = layout.is_periodic(1);
      const unsigned int ny         = layout.n_points(1);
      const bool         wall = !y_periodic && (j == 0 || j + 1 == ny);
      // (diagonal, off-diagonal) of M_y and K_y in row j.
      double m_diag, m_off, k_diag, k_off;
      if (op == FftPressure::Operator::finite_difference)
        {
          m_diag = 1.;
          m_off  = 0.;
          k_diag = 2. / (hy * hy);
          k_off  = (wall ? -2. : -1.) / (hy * hy);
        }
      else
        {
          m_diag = (wall ? 1. : 2.) * hy / 3.;
          m_off  = hy / 6.;
          k_diag = (wall ? 1. : 2.) / hy;
          k_off  = -1. / hy;
        }
      const double a   = ex[0] * ez[1] + ex[1] * ez[0];
      const double c   = ex[1] * ez[1];
      const double off = a * m_off + c * k_off;
      // A wall row has one neighbour; the unused entry is ignored.
      std::array<double, 3> entries = {{off, a * m_diag + c * k_diag, off}};
      if (kx == 0 && kz == 0)
        {
          if (j == 0)
            entries[0] = entries[2] = 0.; // diagonal kept: definite
          if (j == 1)
            entries[0] = 0.;
          if (y_periodic && j + 1 == ny)
            entries[2] = 0.;
        }
      return entries;
    }
  } // namespace



  FftPressure::FftPressure(const LatticeLayout &layout, const Operator op)
    : layout(periodic_in_z(layout))
    , op(op)
    , lines(layout,
            SpectralLines::Centring::vertices,
            [&layout, op](const unsigned int kx,
                          const unsigned int kz,
                          const unsigned int j) {
              return row(layout, op, kx, kz, j);
            })
  {}



  void
  FftPressure::solve(const double *f, double *p)
  {
    auto &buffer = lines.field();
    std::copy(f, f + layout.size(), buffer.begin());
    transform_and_solve(true);
    // Remove the volume-weighted mean (wall points carry half the volume
    // per wall direction).
    const unsigned int nx = layout.n_points(0), ny = layout.n_points(1),
                       nz = layout.n_points(2);
    double sum = 0, volume = 0;
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i)
          {
            const double w = (layout.on_wall(0, i) ? 0.5 : 1.) *
                             (layout.on_wall(1, j) ? 0.5 : 1.);
            sum += w * buffer[layout.index(i, j, k)];
            volume += w;
          }
    const double mean = sum / volume;
    for (std::size_t q = 0; q < layout.size(); ++q)
      p[q] = buffer[q] - mean;
  }



  void
  FftPressure::apply_inverse(const double *f, double *p)
  {
    auto &buffer = lines.field();
    std::copy(f, f + layout.size(), buffer.begin());
    transform_and_solve(false);
    std::copy(buffer.begin(), buffer.end(), p);
  }



  void
  FftPressure::transform_and_solve(const bool consistent)
  {
    const unsigned int nx = layout.n_points(0), ny = layout.n_points(1);
    auto              &buffer = lines.field();
    // The Q1 operator's cosine modes are orthogonal with the wall rows
    // weighted by 1/2: divide the integrated right-hand side by it.
    if (!layout.is_periodic(0) && op == Operator::finite_element)
      for (std::size_t row = 0; row < buffer.size(); row += nx)
        {
          buffer[row] *= 2.;
          buffer[row + nx - 1] *= 2.;
        }
    lines.forward();

    const bool        periodic = layout.is_periodic(1);
    const std::size_t batch    = 2 * lines.n_modes(0) * lines.n_modes(2);
    double *const     x        = lines.modes();
    if (consistent)
      {
        // The singular mode (entries 0 and 1 of each row): zero mean of f
        // weighted by the (half on walls) dual volumes, its row 0 held at
        // zero.
        double f_sum = 0, weight = 0;
        for (unsigned int j = 0; j < ny; ++j)
          {
            const double w = (!periodic && (j == 0 || j + 1 == ny)) ? 0.5 : 1.;
            f_sum += w * x[j * batch];
            weight += w;
          }
        for (unsigned int j = 0; j < ny; ++j)
          x[j * batch] -= f_sum / weight;
        x[0] = x[1] = 0.;
      }
    lines.solve_lines();
    lines.backward();
  }
} // namespace Capsule
