#include <capsule/fluid/lattice/finite_difference_projection.h>

#include <cmath>

namespace Capsule
{
  FiniteDifferenceProjection::FiniteDifferenceProjection(
    const CartesianGrid &grid,
    const LatticeLayout &layout,
    const double         relative_tolerance,
    const bool           use_fft)
    : layout(layout)
    , cg_solver(use_fft ? nullptr :
                          std::make_unique<FiniteDifferencePressure>(grid))
    , fft_solver(use_fft ? std::make_unique<FftPressure>(layout) : nullptr)
    , transfer(grid, layout)
    , tolerance(relative_tolerance)
    , point_values(layout.size())
    , rhs(grid.locally_owned_dofs(), grid.get_communicator())
    , phi(rhs)
  {}



  void
  FiniteDifferenceProjection::divergence(
    const std::array<std::vector<double>, 3> &u,
    std::vector<double>                      &div) const
  {
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          {
            const std::array<unsigned int, 3> ijk = {{i, j, k}};
            const std::size_t                 p   = layout.index(i, j, k);
            double                            sum = 0;
            for (unsigned int d = 0; d < 3; ++d)
              {
                const double h     = layout.spacing(d);
                const bool   wall  = layout.on_wall(d, ijk[d]);
                const bool   first = wall && ijk[d] == 0;
                const bool   last  = wall && ijk[d] != 0;
                // Half dual cells on the walls: one-sided differences.
                const std::size_t up   = p + layout.plus_offset(d, ijk[d]);
                const std::size_t down = p + layout.minus_offset(d, ijk[d]);
                if (first)
                  sum += (u[d][up] - u[d][p]) / h;
                else if (last)
                  sum += (u[d][p] - u[d][down]) / h;
                else
                  sum += (u[d][up] - u[d][down]) / (2. * h);
              }
            div[p] = sum;
          }
  }



  SolveReport
  FiniteDifferenceProjection::project(const double                      dt,
                                      const double                      density,
                                      const std::vector<unsigned char> &on_wall,
                                      std::array<std::vector<double>, 3> &u,
                                      std::vector<double> &pressure)
  {
    divergence(u, point_values);
    for (auto &v : point_values)
      v *= -density / dt;
    SolveReport report;
    if (fft_solver)
      fft_solver->solve(point_values.data(), pressure.data());
    else
      {
        transfer.to_dofs(point_values.data(), rhs);
        // Warm start from the caller's last solution, so that the whole
        // state lives in the lattice arrays (and a checkpoint).
        transfer.to_dofs(pressure.data(), phi);
        report = cg_solver->solve(rhs, phi, tolerance);
        transfer.to_lattice(phi, pressure.data());
      }

    subtract_gradient(pressure, dt / density, nullptr, on_wall, u);
    return report;
  }



  void
  FiniteDifferenceProjection::subtract_gradient(
    const std::vector<double>          &pressure,
    const double                        factor,
    const double                       *weight,
    const std::vector<unsigned char>   &on_wall,
    std::array<std::vector<double>, 3> &u)
  {
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          {
            const std::size_t p = layout.index(i, j, k);
            if (on_wall[p])
              continue;
            const double f = weight ? factor * weight[p] : factor;
            const std::array<unsigned int, 3> ijk = {{i, j, k}};
            for (unsigned int c = 0; c < 3; ++c)
              u[c][p] -= f *
                         (pressure[p + layout.plus_offset(c, ijk[c])] -
                          pressure[p + layout.minus_offset(c, ijk[c])]) /
                         (2. * layout.spacing(c));
          }
  }



  double
  FiniteDifferenceProjection::max_divergence(
    const std::array<std::vector<double>, 3> &u,
    const std::vector<unsigned char>         &on_wall)
  {
    divergence(u, point_values);
    return max_off_wall(point_values, on_wall);
  }
} // namespace Capsule
