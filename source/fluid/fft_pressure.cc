#include <capsule/base/input_error.h>
#include <capsule/fluid/fft_pressure.h>

#include <fftw3.h>

#include <cmath>

namespace Capsule
{
  FftPressure::FftPressure(const LatticeLayout &layout, const Operator op)
    : layout(layout)
    , op(op)
    , x_walls(!layout.is_periodic(0))
    , nx(layout.n_points(0))
    , ny(layout.n_points(1))
    , nz(layout.n_points(2))
    , nkx(x_walls ? nx : nx / 2 + 1)
    , nkz(x_walls ? nz / 2 + 1 : nz)
    , real_buffer(layout.size())
    , spectrum(std::size_t(ny) * nkz * nkx)
    , lower(spectrum.size() * 2)
    , diag(spectrum.size() * 2)
    , upper(spectrum.size() * 2)
    , solver(spectrum.size() * 2)
  {
    if (!layout.is_periodic(2))
      throw InputError("parameter <Pressure solver> in subsection <Fluid>: "
                       "the FFT solve needs a box periodic in z.");
    const double hx = layout.spacing(0), hy = layout.spacing(1),
                 hz       = layout.spacing(2);
    const bool y_periodic = layout.is_periodic(1);
    // Per wave number: the eigenvalues of the 1D operators in x and z,
    // stiffness s and mass m (finite difference: s = second difference,
    // m = 1), at the angle theta = 2 pi k / n of a periodic direction or
    // pi k / (n - 1) of the cosine modes between walls (the node-centred
    // Neumann operators: eigenvectors cos(pi k i / (n - 1)), with the
    // half-weighted wall rows).
    const auto eigen = [op](const double h,
                            const double theta) -> std::array<double, 2> {
      const double c = std::cos(theta);
      if (op == Operator::finite_difference)
        return {{2. / (h * h) * (1. - c), 1.}};
      return {{2. / h * (1. - c), h * (2. + c) / 3.}};
    };
    std::vector<std::array<double, 2>> ex(nkx), ez(nkz);
    for (unsigned int k = 0; k < nkx; ++k)
      ex[k] = eigen(hx, x_walls ? M_PI * k / (nx - 1) : 2. * M_PI * k / nx);
    for (unsigned int k = 0; k < nkz; ++k)
      ez[k] = eigen(hz, 2. * M_PI * k / nz);

    // The y systems of every mode, a M_y + c K_y with a = s_x m_z + m_x s_z
    // and c = m_x m_z. Finite difference: M_y = I, K_y the second
    // difference with the wall rows of the dual half cells divided by their
    // volume, (2/h^2)(p_0 - p_1). Finite element: the 1D Q1 mass and
    // stiffness, natural (Neumann) at the walls. Cyclic when y is periodic.
    // The singular mode decouples row 0 (its off-diagonal entries dropped):
    // solve() holds it at zero, apply_inverse() keeps its diagonal.
    const unsigned int batch = 2 * nkz * nkx;
    for (unsigned int j = 0; j < ny; ++j)
      {
        const bool wall = !y_periodic && (j == 0 || j + 1 == ny);
        // (diagonal, off-diagonal) of M_y and K_y in row j.
        double m_diag, m_off, k_diag, k_off;
        if (op == Operator::finite_difference)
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
        for (unsigned int kz = 0; kz < nkz; ++kz)
          for (unsigned int kx = 0; kx < nkx; ++kx)
            for (unsigned int part = 0; part < 2; ++part)
              {
                const double a = ex[kx][0] * ez[kz][1] + ex[kx][1] * ez[kz][0];
                const double c = ex[kx][1] * ez[kz][1];
                const double off = a * m_off + c * k_off;
                const std::size_t e =
                  std::size_t(j) * batch + 2 * (kz * nkx + kx) + part;
                diag[e] = a * m_diag + c * k_diag;
                // A wall row has one neighbour; the unused entry is ignored.
                lower[e] = upper[e] = off;
                if (kx == 0 && kz == 0)
                  {
                    if (j == 0)
                      upper[e] = lower[e] = 0.; // diag kept: definite
                    if (j == 1)
                      lower[e] = 0.;
                    if (y_periodic && j + 1 == ny)
                      upper[e] = 0.;
                  }
              }
      }

    // Spectra are stored per j-plane, (kz, kx), kx fastest.
    auto *complex_data = reinterpret_cast<fftw_complex *>(spectrum.data());
    if (!x_walls)
      {
        // For every j-plane a 2D real transform over (z, x); x is
        // contiguous, z has stride nx * ny in the lattice.
        const int n[2]          = {int(nz), int(nx)};
        const int real_embed[2] = {int(nz), int(nx * ny)};
        const int spec_embed[2] = {int(nz), int(nkx)};
        forward_plan            = fftw_plan_many_dft_r2c(2,
                                              n,
                                              ny,
                                              real_buffer.data(),
                                              real_embed,
                                              1,
                                              nx,
                                              complex_data,
                                              spec_embed,
                                              1,
                                              nz * nkx,
                                              FFTW_ESTIMATE);
        backward_plan           = fftw_plan_many_dft_c2r(2,
                                               n,
                                               ny,
                                               complex_data,
                                               spec_embed,
                                               1,
                                               nz * nkx,
                                               real_buffer.data(),
                                               real_embed,
                                               1,
                                               nx,
                                               FFTW_ESTIMATE);
        return;
      }
    // Walls in x: a cosine transform (DCT-I) of every x line in place, then
    // a real transform along z of every (i, j) line into the spectrum.
    const int           n_x  = int(nx);
    const fftw_r2r_kind kind = FFTW_REDFT00;
    cosine_plan              = fftw_plan_many_r2r(1,
                                     &n_x,
                                     int(ny * nz),
                                     real_buffer.data(),
                                     nullptr,
                                     1,
                                     int(nx),
                                     real_buffer.data(),
                                     nullptr,
                                     1,
                                     int(nx),
                                     &kind,
                                     FFTW_ESTIMATE);
    fftw_iodim z_forward     = {int(nz), int(nx * ny), int(nkx)};
    fftw_iodim z_backward    = {int(nz), int(nkx), int(nx * ny)};
    fftw_iodim lines_in[2]   = {{int(nx), 1, 1},
                                {int(ny), int(nx), int(nkz * nkx)}};
    fftw_iodim lines_out[2]  = {{int(nx), 1, 1},
                                {int(ny), int(nkz * nkx), int(nx)}};
    forward_plan             = fftw_plan_guru_dft_r2c(1,
                                          &z_forward,
                                          2,
                                          lines_in,
                                          real_buffer.data(),
                                          complex_data,
                                          FFTW_ESTIMATE);
    backward_plan            = fftw_plan_guru_dft_c2r(1,
                                           &z_backward,
                                           2,
                                           lines_out,
                                           complex_data,
                                           real_buffer.data(),
                                           FFTW_ESTIMATE);
  }



  FftPressure::~FftPressure()
  {
    fftw_destroy_plan(static_cast<fftw_plan>(forward_plan));
    fftw_destroy_plan(static_cast<fftw_plan>(backward_plan));
    if (cosine_plan)
      fftw_destroy_plan(static_cast<fftw_plan>(cosine_plan));
  }



  void
  FftPressure::solve(const double *f, double *p)
  {
    std::copy(f, f + layout.size(), real_buffer.begin());
    transform_and_solve(true);
    // Remove the volume-weighted mean (wall points carry half the volume
    // per wall direction).
    double sum = 0, volume = 0;
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i)
          {
            const double w = (layout.on_wall(0, i) ? 0.5 : 1.) *
                             (layout.on_wall(1, j) ? 0.5 : 1.);
            sum += w * real_buffer[layout.index(i, j, k)];
            volume += w;
          }
    const double mean = sum / volume;
    for (std::size_t q = 0; q < layout.size(); ++q)
      p[q] = real_buffer[q] - mean;
  }



  void
  FftPressure::apply_inverse(const double *f, double *p)
  {
    std::copy(f, f + layout.size(), real_buffer.begin());
    transform_and_solve(false);
    std::copy(real_buffer.begin(), real_buffer.end(), p);
  }



  void
  FftPressure::transform_and_solve(const bool consistent)
  {
    if (x_walls)
      {
        // The Q1 operator's cosine modes are orthogonal with the wall rows
        // weighted by 1/2: divide the integrated right-hand side by it.
        if (op == Operator::finite_element)
          for (std::size_t row = 0; row < real_buffer.size(); row += nx)
            {
              real_buffer[row] *= 2.;
              real_buffer[row + nx - 1] *= 2.;
            }
        fftw_execute(static_cast<fftw_plan>(cosine_plan));
      }
    fftw_execute(static_cast<fftw_plan>(forward_plan));

    const bool         periodic = layout.is_periodic(1);
    const unsigned int batch    = 2 * nkz * nkx;
    double *const      x        = reinterpret_cast<double *>(spectrum.data());
    if (consistent)
      {
        // The singular mode (entries 0 and 1 of each row): zero mean of f
        // weighted by the (half on walls) dual volumes.
        double f_sum = 0, weight = 0;
        for (unsigned int j = 0; j < ny; ++j)
          {
            const double w = (!periodic && (j == 0 || j + 1 == ny)) ? 0.5 : 1.;
            f_sum += w * x[std::size_t(j) * batch];
            weight += w;
          }
        for (unsigned int j = 0; j < ny; ++j)
          x[std::size_t(j) * batch] -= f_sum / weight;
      }
    if (consistent)
      x[0] = x[1] = 0.; // the singular mode's row 0 held at zero
    if (periodic)
      solver.solve_periodic_batch(
        lower.data(), diag.data(), upper.data(), x, ny, batch);
    else
      solver.solve_batch(lower.data(), diag.data(), upper.data(), x, ny, batch);

    fftw_execute(static_cast<fftw_plan>(backward_plan));
    if (x_walls)
      fftw_execute(static_cast<fftw_plan>(cosine_plan));
    // A DCT-I of n points applied twice is 2 (n - 1) times the identity.
    const double scale =
      1. / ((x_walls ? 2. * (nx - 1) : double(nx)) * double(nz));
    for (auto &v : real_buffer)
      v *= scale;
  }
} // namespace Capsule
