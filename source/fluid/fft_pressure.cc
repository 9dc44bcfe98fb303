#include <capsule/base/input_error.h>
#include <capsule/fluid/fft_pressure.h>

#include <fftw3.h>

#include <cmath>

namespace Capsule
{
  FftPressure::FftPressure(const LatticeLayout &layout)
    : layout(layout)
    , nx(layout.n_points(0))
    , ny(layout.n_points(1))
    , nz(layout.n_points(2))
    , nkx(layout.n_points(0) / 2 + 1)
    , lambda_x(nkx)
    , lambda_z(nz)
    , real_buffer(layout.size())
    , spectrum(std::size_t(ny) * nz * nkx)
    , lower(spectrum.size() * 2)
    , diag(spectrum.size() * 2)
    , upper(spectrum.size() * 2)
    , solver(spectrum.size() * 2)
  {
    if (!layout.is_periodic(0) || !layout.is_periodic(2))
      throw InputError("parameter <Pressure solver> in subsection <Fluid>: "
                       "the FFT solve needs a box periodic in x and z (simple "
                       "shear, channel, periodic box).");
    const double hx = layout.spacing(0), hz = layout.spacing(2);
    for (unsigned int k = 0; k < nkx; ++k)
      lambda_x[k] = 2. / (hx * hx) * (1. - std::cos(2. * M_PI * k / nx));
    for (unsigned int k = 0; k < nz; ++k)
      lambda_z[k] = 2. / (hz * hz) * (1. - std::cos(2. * M_PI * k / nz));

    // The y systems of every mode: -d^2/dy^2 + lambda_x + lambda_z, with
    // the wall rows of the dual half cells divided by their volume,
    // (2/h^2)(p_0 - p_1) + shift p_0 = f_0, or cyclic when y is periodic.
    // The singular mode holds point 0 at zero (its row and column dropped).
    const double       inv_hy2 = 1. / (layout.spacing(1) * layout.spacing(1));
    const bool         y_periodic = layout.is_periodic(1);
    const unsigned int batch      = 2 * nz * nkx;
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int kz = 0; kz < nz; ++kz)
        for (unsigned int kx = 0; kx < nkx; ++kx)
          for (unsigned int part = 0; part < 2; ++part)
            {
              const std::size_t e =
                std::size_t(j) * batch + 2 * (kz * nkx + kx) + part;
              lower[e] = upper[e] = -inv_hy2;
              diag[e]             = 2. * inv_hy2 + lambda_x[kx] + lambda_z[kz];
              if (!y_periodic && j == 0)
                upper[e] = -2. * inv_hy2;
              if (!y_periodic && j + 1 == ny)
                lower[e] = -2. * inv_hy2;
              if (kx == 0 && kz == 0)
                {
                  if (j == 0)
                    {
                      diag[e]  = 1.;
                      upper[e] = lower[e] = 0.;
                    }
                  if (j == 1)
                    lower[e] = 0.;
                  if (y_periodic && j + 1 == ny)
                    upper[e] = 0.;
                }
            }

    // For every j-plane: a 2D transform over (z, x); x is contiguous, z has
    // stride nx * ny in the lattice. Spectra are stored per plane, (kz, kx).
    const int n[2]          = {int(nz), int(nx)};
    const int real_embed[2] = {int(nz), int(nx * ny)};
    const int spec_embed[2] = {int(nz), int(nkx)};
    auto     *complex_data  = reinterpret_cast<fftw_complex *>(spectrum.data());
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
  }



  FftPressure::~FftPressure()
  {
    fftw_destroy_plan(static_cast<fftw_plan>(forward_plan));
    fftw_destroy_plan(static_cast<fftw_plan>(backward_plan));
  }



  void
  FftPressure::solve(const double *f, double *p)
  {
    std::copy(f, f + layout.size(), real_buffer.begin());
    fftw_execute(static_cast<fftw_plan>(forward_plan));

    const bool         periodic = layout.is_periodic(1);
    const unsigned int batch    = 2 * nz * nkx;
    double *const      x        = reinterpret_cast<double *>(spectrum.data());
    // The singular mode (entries 0 and 1 of each row): consistency with
    // the constant null space, zero mean of f weighted by the (half on
    // walls) dual volumes; then the point held at zero.
    double f_sum = 0, weight = 0;
    for (unsigned int j = 0; j < ny; ++j)
      {
        const double w = (!periodic && (j == 0 || j + 1 == ny)) ? 0.5 : 1.;
        f_sum += w * x[std::size_t(j) * batch];
        weight += w;
      }
    for (unsigned int j = 0; j < ny; ++j)
      x[std::size_t(j) * batch] -= f_sum / weight;
    x[0] = x[1] = 0.;
    if (periodic)
      solver.solve_periodic_batch(
        lower.data(), diag.data(), upper.data(), x, ny, batch);
    else
      solver.solve_batch(lower.data(), diag.data(), upper.data(), x, ny, batch);

    fftw_execute(static_cast<fftw_plan>(backward_plan));
    // Normalize the transform and remove the volume-weighted mean (wall
    // points carry half the volume).
    const double scale = 1. / (double(nx) * nz);
    double       sum = 0, volume = 0;
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        {
          const double w = (!periodic && (j == 0 || j + 1 == ny)) ? 0.5 : 1.;
          for (unsigned int i = 0; i < nx; ++i)
            {
              const std::size_t q = layout.index(i, j, k);
              p[q]                = real_buffer[q] * scale;
              sum += w * p[q];
              volume += w;
            }
        }
    const double mean = sum / volume;
    for (std::size_t q = 0; q < layout.size(); ++q)
      p[q] -= mean;
  }
} // namespace Capsule
