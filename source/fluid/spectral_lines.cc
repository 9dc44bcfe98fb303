#include <capsule/fluid/spectral_lines.h>

#include <deal.II/base/exceptions.h>

#include <fftw3.h>

#include <cmath>

namespace Capsule
{
  SpectralLines::SpectralLines(const LatticeLayout &layout,
                               const Centring       centring,
                               const Row           &row)
    : layout(layout)
    , x_walls(!layout.is_periodic(0))
    , nx(layout.n_points(0))
    , ny(layout.n_points(1))
    , nz(layout.n_points(2))
    , nkx(x_walls ? nx : nx / 2 + 1)
    , nkz(x_walls ? nz / 2 + 1 : nz)
    , scale(1. / ((!x_walls                       ? double(nx) :
                   centring == Centring::vertices ? 2. * (nx - 1) :
                                                    2. * nx) *
                  nz))
    , real_buffer(layout.size())
    , spectrum(std::size_t(ny) * nkz * nkx)
  {
    Assert(layout.is_periodic(2), dealii::ExcInternalError());
    const std::size_t batch = 2 * std::size_t(nkz) * nkx;
    lines.reinit(ny, batch, layout.is_periodic(1), batch);
    double *const lower = lines.lower(), *const diag = lines.diagonal(),
                  *const upper = lines.upper();
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int kz = 0; kz < nkz; ++kz)
        for (unsigned int kx = 0; kx < nkx; ++kx)
          {
            const auto        entries = row(kx, kz, j);
            const std::size_t e       = j * batch + 2 * (kz * nkx + kx);
            for (unsigned int part = 0; part < 2; ++part)
              {
                lower[e + part] = entries[0];
                diag[e + part]  = entries[1];
                upper[e + part] = entries[2];
              }
          }
    lines.factorize();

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
      }
    else
      {
        // Walls in x: a cosine transform of every x line in place, then a
        // real transform along z of every (i, j) line into the spectrum.
        const int           n_x = int(nx);
        const bool          dct_one = centring == Centring::vertices;
        const fftw_r2r_kind to_cosine   = dct_one ? FFTW_REDFT00 : FFTW_REDFT10,
                            from_cosine = dct_one ? FFTW_REDFT00 : FFTW_REDFT01;
        for (auto [plan, kind] : {std::pair{&cosine_forward, &to_cosine},
                                  std::pair{&cosine_backward, &from_cosine}})
          *plan = fftw_plan_many_r2r(1,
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
                                     kind,
                                     FFTW_ESTIMATE);
        fftw_iodim z_forward    = {int(nz), int(nx * ny), int(nkx)};
        fftw_iodim z_backward   = {int(nz), int(nkx), int(nx * ny)};
        fftw_iodim lines_in[2]  = {{int(nx), 1, 1},
                                   {int(ny), int(nx), int(nkz * nkx)}};
        fftw_iodim lines_out[2] = {{int(nx), 1, 1},
                                   {int(ny), int(nkz * nkx), int(nx)}};
        forward_plan            = fftw_plan_guru_dft_r2c(1,
                                              &z_forward,
                                              2,
                                              lines_in,
                                              real_buffer.data(),
                                              complex_data,
                                              FFTW_ESTIMATE);
        backward_plan           = fftw_plan_guru_dft_c2r(1,
                                               &z_backward,
                                               2,
                                               lines_out,
                                               complex_data,
                                               real_buffer.data(),
                                               FFTW_ESTIMATE);
        AssertThrow(cosine_forward && cosine_backward,
                    dealii::ExcMessage("FFTW could not plan a cosine "
                                       "transform of the pressure solve"));
      }
    AssertThrow(forward_plan && backward_plan,
                dealii::ExcMessage("FFTW could not plan the pressure solve"));
  }



  SpectralLines::~SpectralLines()
  {
    for (void *plan :
         {forward_plan, backward_plan, cosine_forward, cosine_backward})
      if (plan)
        fftw_destroy_plan(static_cast<fftw_plan>(plan));
  }



  unsigned int
  SpectralLines::n_modes(const unsigned int d) const
  {
    Assert(d == 0 || d == 2, dealii::ExcIndexRange(d, 0, 3));
    return d == 0 ? nkx : nkz;
  }



  double
  SpectralLines::angle(const LatticeLayout &layout,
                       const Centring       centring,
                       const unsigned int   d,
                       const unsigned int   k)
  {
    const unsigned int n = layout.n_points(d);
    if (layout.is_periodic(d))
      return 2. * M_PI * k / n;
    return M_PI * k / (centring == Centring::vertices ? n - 1 : n);
  }



  std::vector<double> &
  SpectralLines::field()
  {
    return real_buffer;
  }



  void
  SpectralLines::forward()
  {
    if (cosine_forward)
      fftw_execute(static_cast<fftw_plan>(cosine_forward));
    fftw_execute(static_cast<fftw_plan>(forward_plan));
  }



  double *
  SpectralLines::modes()
  {
    return reinterpret_cast<double *>(spectrum.data());
  }



  void
  SpectralLines::solve_lines()
  {
    const std::size_t batch = 2 * std::size_t(nkz) * nkx;
    lines.solve(modes(), batch, batch);
  }



  void
  SpectralLines::backward()
  {
    fftw_execute(static_cast<fftw_plan>(backward_plan));
    if (cosine_backward)
      fftw_execute(static_cast<fftw_plan>(cosine_backward));
    for (auto &v : real_buffer)
      v *= scale;
  }
} // namespace Capsule
