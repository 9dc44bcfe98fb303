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
    , lower(ny)
    , diag(ny)
    , upper(ny)
    , re(ny)
    , im(ny)
    , solver(ny)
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

    const double      hy       = layout.spacing(1);
    const double      inv_hy2  = 1. / (hy * hy);
    const bool        periodic = layout.is_periodic(1);
    const std::size_t plane    = std::size_t(nz) * nkx;
    for (unsigned int kz = 0; kz < nz; ++kz)
      for (unsigned int kx = 0; kx < nkx; ++kx)
        {
          const double shift = lambda_x[kx] + lambda_z[kz];
          for (unsigned int j = 0; j < ny; ++j)
            {
              lower[j] = upper[j] = -inv_hy2;
              diag[j]             = 2. * inv_hy2 + shift;
              const auto &s       = spectrum[j * plane + kz * nkx + kx];
              re[j]               = s.real();
              im[j]               = s.imag();
            }
          const bool singular = kx == 0 && kz == 0;
          if (singular)
            {
              // Consistency with the constant null space: zero mean of f,
              // weighted by the (half on walls) dual volumes.
              double sum = 0, weight = 0;
              for (unsigned int j = 0; j < ny; ++j)
                {
                  const double w =
                    (!periodic && (j == 0 || j + 1 == ny)) ? 0.5 : 1.;
                  sum += w * re[j];
                  weight += w;
                }
              for (unsigned int j = 0; j < ny; ++j)
                re[j] -= sum / weight;
            }
          if (periodic)
            {
              if (singular)
                {
                  // Hold point 0 at zero: drop its row and column.
                  lower[1]      = 0.;
                  upper[ny - 1] = 0.;
                  diag[0]       = 1.;
                  upper[0] = lower[0] = 0.;
                  re[0] = im[0] = 0.;
                }
              solver.solve_periodic(
                lower.data(), diag.data(), upper.data(), re.data(), ny);
              solver.solve_periodic(
                lower.data(), diag.data(), upper.data(), im.data(), ny);
            }
          else
            {
              // Wall rows of the dual half cells, divided by their volume:
              // (2/h^2)(p_0 - p_1) + shift p_0 = f_0.
              upper[0]      = -2. * inv_hy2;
              lower[ny - 1] = -2. * inv_hy2;
              if (singular)
                {
                  diag[0]  = 1.;
                  upper[0] = 0.;
                  lower[1] = 0.;
                  re[0] = im[0] = 0.;
                }
              solver.solve(
                lower.data(), diag.data(), upper.data(), re.data(), ny);
              solver.solve(
                lower.data(), diag.data(), upper.data(), im.data(), ny);
            }
          for (unsigned int j = 0; j < ny; ++j)
            spectrum[j * plane + kz * nkx + kx] = {re[j], im[j]};
        }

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
