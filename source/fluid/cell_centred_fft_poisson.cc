#include <capsule/fluid/cell_centred_fft_poisson.h>

#include <deal.II/base/exceptions.h>

#include <fftw3.h>

#include <algorithm>
#include <cmath>

namespace Capsule
{
  CellCentredFftPoisson::CellCentredFftPoisson(const LatticeLayout &cells)
    : inverse_eigenvalue(cells.size())
    , buffer(cells.size())
  {
    std::array<std::vector<double>, 3> eigen;
    std::array<fftw_r2r_kind, 3>       kind, inverse_kind;
    double                             scaling = 1;
    for (unsigned int d = 0; d < 3; ++d)
      {
        const unsigned int n = cells.n_points(d);
        const double       h = cells.spacing(d);
        eigen[d].resize(n);
        for (unsigned int k = 0; k < n; ++k)
          {
            // Halfcomplex order of R2HC: frequency k up to n/2, then n - k.
            const double theta = cells.is_periodic(d) ?
                                   2. * M_PI * std::min(k, n - k) / n :
                                   M_PI * k / n;
            eigen[d][k]        = 2. / (h * h) * (1. - std::cos(theta));
          }
        kind[d]         = cells.is_periodic(d) ? FFTW_R2HC : FFTW_REDFT10;
        inverse_kind[d] = cells.is_periodic(d) ? FFTW_HC2R : FFTW_REDFT01;
        scaling *= cells.is_periodic(d) ? n : 2. * n;
      }
    for (unsigned int k = 0; k < cells.n_points(2); ++k)
      for (unsigned int j = 0; j < cells.n_points(1); ++j)
        for (unsigned int i = 0; i < cells.n_points(0); ++i)
          {
            const double lambda = eigen[0][i] + eigen[1][j] + eigen[2][k];
            inverse_eigenvalue[cells.index(i, j, k)] =
              (i == 0 && j == 0 && k == 0) ? 0. : 1. / (lambda * scaling);
          }
    // FFTW's row-major order: z is the slowest index of the lattice.
    // FFTW_ESTIMATE, not MEASURE (2 ms faster per solve at 64 x 64 x 32):
    // a measured plan may differ between ranks and runs, and every rank
    // must compute the same replicated field to the last bit.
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
    AssertThrow(forward && backward,
                dealii::ExcMessage("FFTW could not plan the pressure solve"));
  }



  CellCentredFftPoisson::~CellCentredFftPoisson()
  {
    fftw_destroy_plan(static_cast<fftw_plan>(forward));
    fftw_destroy_plan(static_cast<fftw_plan>(backward));
  }



  SolveReport
  CellCentredFftPoisson::solve(std::vector<double> &field)
  {
    AssertDimension(field.size(), buffer.size());
    std::copy(field.begin(), field.end(), buffer.begin());
    fftw_execute(static_cast<fftw_plan>(forward));
    for (std::size_t q = 0; q < buffer.size(); ++q)
      buffer[q] *= inverse_eigenvalue[q];
    fftw_execute(static_cast<fftw_plan>(backward));
    std::copy(buffer.begin(), buffer.end(), field.begin());
    return {};
  }
} // namespace Capsule
