#include <capsule/fluid/staggered/cell_centred_fft_poisson.h>

#include <deal.II/base/exceptions.h>

#include <fftw3.h>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  namespace
  {
    /** Eigenvalue of the 1D cell-centred -d^2/dx^2 for mode @p k of @p n
     * points: Fourier frequency min(k, n - k) if @p periodic, cosine mode
     * k between walls. */
    double
    eigenvalue(const unsigned int k,
               const unsigned int n,
               const double       h,
               const bool         periodic)
    {
      const double theta =
        periodic ? 2. * M_PI * std::min(k, n - k) / n : M_PI * k / n;
      return 2. / (h * h) * (1. - std::cos(theta));
    }
  } // namespace



  CellCentredFftPoisson::CellCentredFftPoisson(const LatticeLayout &cells)
    : lines_in_y(cells.is_periodic(2) && !cells.is_periodic(1) &&
                 cells.n_points(1) >= 2)
    , n_y(cells.n_points(1))
    , buffer(cells.size())
  {
    if (lines_in_y)
      plan_lines(cells);
    else
      plan_cube(cells);
    AssertThrow(forward && backward,
                dealii::ExcMessage("FFTW could not plan the pressure solve"));
  }



  // FFTW_ESTIMATE, not MEASURE: a measured plan may differ between ranks
  // and runs, and every rank must compute the same replicated field to the
  // last bit.
  void
  CellCentredFftPoisson::plan_cube(const LatticeLayout &cells)
  {
    std::array<fftw_r2r_kind, 3> kind, inverse_kind;
    double                       scaling = 1;
    for (unsigned int d = 0; d < 3; ++d)
      {
        kind[d]         = cells.is_periodic(d) ? FFTW_R2HC : FFTW_REDFT10;
        inverse_kind[d] = cells.is_periodic(d) ? FFTW_HC2R : FFTW_REDFT01;
        scaling *=
          cells.is_periodic(d) ? cells.n_points(d) : 2. * cells.n_points(d);
      }
    inverse_eigenvalue.resize(cells.size());
    for (unsigned int k = 0; k < cells.n_points(2); ++k)
      for (unsigned int j = 0; j < cells.n_points(1); ++j)
        for (unsigned int i = 0; i < cells.n_points(0); ++i)
          {
            double                            lambda = 0;
            const std::array<unsigned int, 3> mode   = {{i, j, k}};
            for (unsigned int d = 0; d < 3; ++d)
              lambda += eigenvalue(mode[d],
                                   cells.n_points(d),
                                   cells.spacing(d),
                                   cells.is_periodic(d));
            inverse_eigenvalue[cells.index(i, j, k)] =
              (i == 0 && j == 0 && k == 0) ? 0. : 1. / (lambda * scaling);
          }
    // FFTW's row-major order: z is the slowest index of the lattice.
    const int n0 = cells.n_points(2), n1 = cells.n_points(1),
              n2 = cells.n_points(0);
    forward      = fftw_plan_r2r_3d(n0,
                               n1,
                               n2,
                               buffer.data(),
                               buffer.data(),
                               kind[2],
                               kind[1],
                               kind[0],
                               FFTW_ESTIMATE);
    backward     = fftw_plan_r2r_3d(n0,
                                n1,
                                n2,
                                buffer.data(),
                                buffer.data(),
                                inverse_kind[2],
                                inverse_kind[1],
                                inverse_kind[0],
                                FFTW_ESTIMATE);
  }



  void
  CellCentredFftPoisson::plan_lines(const LatticeLayout &cells)
  {
    const int  nx = cells.n_points(0), ny = n_y, nz = cells.n_points(2);
    const bool x_periodic = cells.is_periodic(0);
    // x periodic: a 2D r2c transform over (z, x), x halved; x walls: the
    // cosine transform along x, then a 1D r2c transform along z, z halved.
    m_x = x_periodic ? nx / 2 + 1 : nx;
    m_z = x_periodic ? nz : nz / 2 + 1;
    spectrum.resize(std::size_t(m_x) * ny * m_z);
    auto *const spectral = reinterpret_cast<fftw_complex *>(spectrum.data());
    const int   mx       = m_x;
    double      scaling;
    if (x_periodic)
      {
        fftw_iodim in[2]  = {{nz, nx * ny, mx * ny}, {nx, 1, 1}};
        fftw_iodim in_y   = {ny, nx, mx};
        fftw_iodim out[2] = {{nz, mx * ny, nx * ny}, {nx, 1, 1}};
        fftw_iodim out_y  = {ny, mx, nx};
        forward           = fftw_plan_guru_dft_r2c(
          2, in, 1, &in_y, buffer.data(), spectral, FFTW_ESTIMATE);
        backward = fftw_plan_guru_dft_c2r(
          2, out, 1, &out_y, spectral, buffer.data(), FFTW_ESTIMATE);
        scaling = double(nx) * nz;
      }
    else
      {
        fftw_iodim          line        = {nx, 1, 1};
        fftw_iodim          others      = {ny * nz, nx, nx};
        const fftw_r2r_kind to_cosine   = FFTW_REDFT10,
                            from_cosine = FFTW_REDFT01;
        cosine_forward                  = fftw_plan_guru_r2r(1,
                                            &line,
                                            1,
                                            &others,
                                            buffer.data(),
                                            buffer.data(),
                                            &to_cosine,
                                            FFTW_ESTIMATE);
        cosine_backward                 = fftw_plan_guru_r2r(1,
                                             &line,
                                             1,
                                             &others,
                                             buffer.data(),
                                             buffer.data(),
                                             &from_cosine,
                                             FFTW_ESTIMATE);
        AssertThrow(cosine_forward && cosine_backward,
                    dealii::ExcMessage(
                      "FFTW could not plan the pressure solve"));
        fftw_iodim z     = {nz, nx * ny, nx * ny};
        fftw_iodim xy[2] = {{ny, nx, nx}, {nx, 1, 1}};
        forward          = fftw_plan_guru_dft_r2c(
          1, &z, 2, xy, buffer.data(), spectral, FFTW_ESTIMATE);
        backward = fftw_plan_guru_dft_c2r(
          1, &z, 2, xy, spectral, buffer.data(), FFTW_ESTIMATE);
        scaling = 2. * nx * nz;
      }

    // Row j of line (i, k): (-x_(j-1) + 2 x_j - x_(j+1)) / h^2 + lambda x_j,
    // a wall's mirror at both ends; the constant mode's row 0 is x_0 = 0.
    const double h2 = cells.spacing(1) * cells.spacing(1);
    rhs_factor.resize(spectrum.size());
    carry_factor.resize(spectrum.size());
    upper_factor.resize(spectrum.size());
    for (unsigned int k = 0; k < m_z; ++k)
      for (unsigned int i = 0; i < m_x; ++i)
        {
          const double lambda =
            eigenvalue(i, nx, cells.spacing(0), x_periodic) +
            eigenvalue(k, nz, cells.spacing(2), true);
          const bool singular    = i == 0 && k == 0;
          double     upper_prime = 0;
          for (unsigned int j = 0; j < n_y; ++j)
            {
              const std::size_t q = i + m_x * (j + std::size_t(n_y) * k);
              if (singular && j == 0)
                {
                  rhs_factor[q] = carry_factor[q] = upper_factor[q] = 0.;
                  upper_prime                                       = 0.;
                  continue;
                }
              const double neighbours = (j > 0) + (j + 1 < n_y);
              const double diagonal   = neighbours / h2 + lambda;
              const double lower      = j > 0 ? -1. / h2 : 0.;
              const double upper      = j + 1 < n_y ? -1. / h2 : 0.;
              const double pivot      = diagonal - lower * upper_prime;
              upper_prime             = upper / pivot;
              rhs_factor[q]           = 1. / (pivot * scaling);
              carry_factor[q]         = -lower / pivot;
              upper_factor[q]         = upper_prime;
            }
        }
  }



  CellCentredFftPoisson::~CellCentredFftPoisson()
  {
    for (void *plan : {forward, backward, cosine_forward, cosine_backward})
      if (plan)
        fftw_destroy_plan(static_cast<fftw_plan>(plan));
  }



  void
  CellCentredFftPoisson::solve_lines()
  {
    const std::size_t plane = std::size_t(m_x) * n_y;
    // The constant mode: f made mean-free along its line (the compatible
    // part), x_0 = 0, then the mean removed again.
    std::complex<double> mean = 0;
    for (unsigned int j = 0; j < n_y; ++j)
      mean += spectrum[j * std::size_t(m_x)];
    mean /= double(n_y);
    for (unsigned int j = 0; j < n_y; ++j)
      spectrum[j * std::size_t(m_x)] -= mean;

    for (unsigned int k = 0; k < m_z; ++k)
      {
        std::complex<double> *s = &spectrum[k * plane];
        const double         *a = &rhs_factor[k * plane];
        const double         *b = &carry_factor[k * plane];
        const double         *c = &upper_factor[k * plane];
        for (unsigned int i = 0; i < m_x; ++i)
          s[i] *= a[i];
        for (unsigned int j = 1; j < n_y; ++j)
          {
            const std::size_t row = j * std::size_t(m_x);
            for (unsigned int i = 0; i < m_x; ++i)
              s[row + i] =
                s[row + i] * a[row + i] + s[row - m_x + i] * b[row + i];
          }
        for (unsigned int j = n_y - 1; j-- > 0;)
          {
            const std::size_t row = j * std::size_t(m_x);
            for (unsigned int i = 0; i < m_x; ++i)
              s[row + i] -= c[row + i] * s[row + m_x + i];
          }
      }

    mean = 0;
    for (unsigned int j = 0; j < n_y; ++j)
      mean += spectrum[j * std::size_t(m_x)];
    mean /= double(n_y);
    for (unsigned int j = 0; j < n_y; ++j)
      spectrum[j * std::size_t(m_x)] -= mean;
  }



  SolveReport
  CellCentredFftPoisson::solve(std::vector<double> &field)
  {
    AssertDimension(field.size(), buffer.size());
    std::copy(field.begin(), field.end(), buffer.begin());
    if (lines_in_y)
      {
        if (cosine_forward)
          fftw_execute(static_cast<fftw_plan>(cosine_forward));
        fftw_execute(static_cast<fftw_plan>(forward));
        solve_lines();
        fftw_execute(static_cast<fftw_plan>(backward));
        if (cosine_backward)
          fftw_execute(static_cast<fftw_plan>(cosine_backward));
      }
    else
      {
        fftw_execute(static_cast<fftw_plan>(forward));
        for (std::size_t q = 0; q < buffer.size(); ++q)
          buffer[q] *= inverse_eigenvalue[q];
        fftw_execute(static_cast<fftw_plan>(backward));
      }
    std::copy(buffer.begin(), buffer.end(), field.begin());
    return {};
  }
} // namespace Capsule
