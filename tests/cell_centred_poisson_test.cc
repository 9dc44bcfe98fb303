// The staggered grid's cell-centred pressure Poisson solves invert the
// 7-point operator (periodic wrap, Neumann mirror at walls) exactly: the
// FFT solve on every kind of box (its line path with z periodic and y
// walls, x periodic or between walls; its three-dimensional transform
// otherwise), CG + AMG to its tolerance; both return mean-free fields.
#include <capsule/fluid/staggered/cell_centred_poisson.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace Capsule;

namespace
{
  /** -Lap_h phi on the cells of @p l. */
  std::vector<double>
  minus_laplacian(const LatticeLayout &l, const std::vector<double> &phi)
  {
    std::vector<double> f(l.size(), 0.);
    for (unsigned int k = 0; k < l.n_points(2); ++k)
      for (unsigned int j = 0; j < l.n_points(1); ++j)
        for (unsigned int i = 0; i < l.n_points(0); ++i)
          {
            const std::array<unsigned int, 3> s = {{i, j, k}};
            const std::size_t                 q = l.index(i, j, k);
            for (unsigned int d = 0; d < 3; ++d)
              for (const int step : {-1, 1})
                {
                  const int n = l.n_points(d);
                  int       t = int(s[d]) + step;
                  if (t < 0 || t >= n)
                    {
                      if (!l.is_periodic(d))
                        continue; // the mirror: no flux through a wall
                      t = (t + n) % n;
                    }
                  auto neighbour = s;
                  neighbour[d]   = t;
                  const double h = l.spacing(d);
                  f[q] +=
                    (phi[q] -
                     phi[l.index(neighbour[0], neighbour[1], neighbour[2])]) /
                    (h * h);
                }
          }
    return f;
  }
} // namespace

TEST(CellCentredPoisson, SolvesInvertTheOperatorOnEveryBox)
{
  const std::vector<std::array<bool, 3>> boxes = {{{true, false, true}},
                                                  {{false, false, true}},
                                                  {{true, true, true}},
                                                  {{true, false, false}}};
  for (const auto &periodic : boxes)
    for (const PressureSolver solver : {PressureSolver::finite_difference_fft,
                                        PressureSolver::finite_difference})
      {
        const LatticeLayout cells =
          LatticeLayout::with_points({{12, 10, 8}},
                                     periodic,
                                     {{0.3, 0.25, 0.4}});
        std::mt19937                           random(3);
        std::uniform_real_distribution<double> value(-1., 1.);
        std::vector<double>                    phi(cells.size());
        for (double &v : phi)
          v = value(random);
        const double mean =
          std::accumulate(phi.begin(), phi.end(), 0.) / phi.size();
        for (double &v : phi)
          v -= mean;

        // A constant added to f is ignored (its mean is not compatible).
        std::vector<double> field = minus_laplacian(cells, phi);
        for (double &v : field)
          v += 0.7;
        auto poisson =
          CellCentredPoisson::create(solver, cells, MPI_COMM_SELF, 1e-12);
        poisson->solve(field);
        double error = 0;
        for (std::size_t q = 0; q < phi.size(); ++q)
          error = std::max(error, std::abs(field[q] - phi[q]));
        const double tolerance =
          solver == PressureSolver::finite_difference_fft ? 1e-12 : 1e-8;
        EXPECT_LT(error, tolerance)
          << "periodic " << periodic[0] << periodic[1] << periodic[2]
          << ", solver " << int(solver);
        EXPECT_LT(std::abs(std::accumulate(field.begin(), field.end(), 0.)) /
                    field.size(),
                  1e-13);
      }
}
