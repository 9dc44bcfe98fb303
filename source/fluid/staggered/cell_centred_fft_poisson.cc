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
    : n_y(cells.n_points(1))
  {
    if (cells.is_periodic(2) && !cells.is_periodic(1) && cells.n_points(1) >= 2)
      {
        // Row j of mode (kx, kz): (-x_(j-1) + 2 x_j - x_(j+1)) / h^2 +
        // lambda x_j, a wall's mirror at both ends; the constant mode's
        // row 0 is x_0 = 0, decoupled.
        const double h2 = cells.spacing(1) * cells.spacing(1);
        lines = std::make_unique<SpectralLines>(
          cells,
          SpectralLines::Centring::cells,
          [&](const unsigned int kx,
              const unsigned int kz,
              const unsigned int j) -> std::array<double, 3> {
            const bool singular = kx == 0 && kz == 0;
            if (singular && j == 0)
              return {{0., 1., 0.}};
            const double lambda =
              eigenvalue(kx,
                         cells.n_points(0),
                         cells.spacing(0),
                         cells.is_periodic(0)) +
              eigenvalue(kz, cells.n_points(2), cells.spacing(2), true);
            const double neighbours = (j > 0) + (j + 1 < n_y);
            return {{j > (singular ? 1u : 0u) ? -1. / h2 : 0.,
                     neighbours / h2 + lambda,
                     j + 1 < n_y ? -1. / h2 : 0.}};
          });
      }
    else
      {
        buffer.resize(cells.size());
        plan_cube(cells);
        AssertThrow(forward && backward,
                    dealii::ExcMessage(
                      "FFTW could not plan the pressure solve"));
      }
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



  CellCentredFftPoisson::~CellCentredFftPoisson()
  {
    for (void *plan : {forward, backward})
      if (plan)
        fftw_destroy_plan(static_cast<fftw_plan>(plan));
  }



  SolveReport
  CellCentredFftPoisson::solve(std::vector<double> &field)
  {
    if (!lines)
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
    auto &values = lines->field();
    AssertDimension(field.size(), values.size());
    std::copy(field.begin(), field.end(), values.begin());
    lines->forward();
    // The constant mode (entries 0 and 1 of each y plane): f made mean-free
    // along its line (the compatible part), x_0 = 0, then the mean removed
    // again.
    double *const     x     = lines->modes();
    const std::size_t plane = 2 * lines->n_modes(0) * lines->n_modes(2);
    const auto        remove_mean = [&]() {
      for (unsigned int part = 0; part < 2; ++part)
        {
          double mean = 0;
          for (unsigned int j = 0; j < n_y; ++j)
            mean += x[j * plane + part];
          mean /= double(n_y);
          for (unsigned int j = 0; j < n_y; ++j)
            x[j * plane + part] -= mean;
        }
    };
    remove_mean();
    x[0] = x[1] = 0.;
    lines->solve_lines();
    remove_mean();
    lines->backward();
    std::copy(values.begin(), values.end(), field.begin());
    return {};
  }
} // namespace Capsule
