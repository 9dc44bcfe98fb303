// Both pressure projections on a pure gradient field u* = grad psi with
// zero normal component on the walls: the exact projection removes it all
// and returns phi = (rho/dt) psi. Checked: second-order convergence of
// phi and of the left-over velocity, FD and FE agreeing to the
// discretization difference, the FD CG solve against a direct solve, no
// checkerboard.
#include <capsule/fluid/fft_pressure.h>
#include <capsule/fluid/finite_difference_pressure.h>
#include <capsule/fluid/lattice/vertex_projection.h>
#include <capsule/fluid/lattice_transfer.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/lac/trilinos_solver.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace Capsule;

namespace
{
  const double Lx = 2., Ly = 1., Lz = 1., rho = 0.7, dt = 0.01;

  /** psi with d psi / dy = 0 on y = -+Ly/2, periodic in x and z. */
  double
  psi(const double x, const double y, const double z)
  {
    return std::cos(2 * M_PI * x / Lx) * std::cos(M_PI * (y + Ly / 2) / Ly) *
             std::cos(2 * M_PI * z / Lz) +
           0.5 * std::sin(2 * M_PI * x / Lx);
  }

  struct Result
  {
    double              pressure_error, velocity_left, checkerboard;
    std::vector<double> pressure;
    unsigned int        iterations;
  };

  /** With @p y_periodic, or without @p x_periodic, the field is sampled
   * the same way but has no exact solution (it jumps across y = -+Ly/2, or
   * has a normal component on the x walls): for comparisons only. */
  Result
  project_gradient(const std::string &solver,
                   const unsigned int n,
                   const bool         fft_preconditioner = false,
                   const bool         y_periodic         = false,
                   const bool         x_periodic         = true)
  {
    const std::array<unsigned int, 3> cells = {{n, n / 2, n / 2}};
    const std::array<bool, 3> periodic      = {{x_periodic, y_periodic, true}};
    const CartesianGrid grid(MPI_COMM_WORLD, {{Lx, Ly, Lz}}, cells, periodic);
    const LatticeLayout layout(cells,
                               periodic,
                               {{Lx / n, 2 * Ly / n, 2 * Lz / n}});
    auto                projection =
      make_vertex_projection(solver, grid, layout, 1e-12, fft_preconditioner);

    std::array<std::vector<double>, 3> u;
    std::vector<double>        exact(layout.size()), pressure(layout.size());
    std::vector<unsigned char> on_wall(layout.size(), 0);
    for (auto &c : u)
      c.assign(layout.size(), 0.);
    const double kx = 2 * M_PI / Lx, ky = M_PI / Ly, kz = 2 * M_PI / Lz;
    for (unsigned int k = 0; k < layout.n_points(2); ++k)
      for (unsigned int j = 0; j < layout.n_points(1); ++j)
        for (unsigned int i = 0; i < layout.n_points(0); ++i)
          {
            const double x  = -Lx / 2 + i * layout.spacing(0),
                         y  = -Ly / 2 + j * layout.spacing(1),
                         z  = -Lz / 2 + k * layout.spacing(2);
            const auto   p  = layout.index(i, j, k);
            const double cx = std::cos(kx * x),
                         cy = std::cos(ky * (y + Ly / 2)),
                         cz = std::cos(kz * z);
            u[0][p]         = -kx * std::sin(kx * x) * cy * cz + 0.5 * kx * cx;
            u[1][p]         = -ky * cx * std::sin(ky * (y + Ly / 2)) * cz;
            u[2][p]         = -kz * cx * cy * std::sin(kz * z);
            exact[p]        = rho / dt * psi(x, y, z);
            on_wall[p]      = (!y_periodic && (j == 0 || j == n / 2)) ||
                         (!x_periodic && (i == 0 || i == n));
          }
    const auto report = projection->project(dt, rho, on_wall, u, pressure);

    Result r{0.,
             0.,
             layout.checkerboard(pressure.data()),
             pressure,
             report.iterations};
    // phi is fixed up to a constant: compare after removing the means.
    double mean_p = 0, mean_e = 0;
    for (std::size_t p = 0; p < layout.size(); ++p)
      {
        mean_p += pressure[p] / layout.size();
        mean_e += exact[p] / layout.size();
      }
    for (std::size_t p = 0; p < layout.size(); ++p)
      {
        r.pressure_error =
          std::max(r.pressure_error,
                   std::abs(pressure[p] - mean_p - exact[p] + mean_e) /
                     (rho / dt));
        if (!on_wall[p])
          for (unsigned int c = 0; c < 3; ++c)
            r.velocity_left = std::max(r.velocity_left, std::abs(u[c][p]));
      }
    return r;
  }
} // namespace

TEST(PressureProjection, GradientFieldIsRemovedAtSecondOrder)
{
  for (const std::string solver :
       {"finite difference", "finite difference FFT", "finite element"})
    {
      std::vector<Result> results;
      for (const unsigned int n : {16u, 32u, 64u})
        {
          results.push_back(project_gradient(solver, n));
          if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cout << solver << ", n = " << n << ": phi error "
                      << results.back().pressure_error << ", |u| left "
                      << results.back().velocity_left << ", checkerboard "
                      << results.back().checkerboard << std::endl;
        }
      for (unsigned int k = 0; k + 1 < results.size(); ++k)
        {
          EXPECT_GT(std::log2(results[k].pressure_error /
                              results[k + 1].pressure_error),
                    1.8)
            << solver;
          EXPECT_GT(std::log2(results[k].velocity_left /
                              results[k + 1].velocity_left),
                    1.8)
            << solver;
        }
      for (const auto &r : results)
        EXPECT_LT(r.checkerboard, 1e-3) << solver;
    }
}

TEST(PressureProjection, FiniteElementFftPreconditionerMatchesAmg)
{
  // The FFT inverse of the uniform-mesh Q1 operator (walls in y, y
  // periodic too, or walls in x and y: cosine modes) preconditions the
  // same CG: the same solution, in a few
  // steps whatever n (the CG operator, pinned, and the FFT one, with its
  // singular mode's row decoupled, differ by a few rank-one terms).
  // Measured to 1e-12: 5-6 steps at n = 16 and 32; AMG 2 (its coarse
  // direct solve takes most of the small problem) and 21-22.
  for (const int walls : {0, 1, 2}) // in y; none; in x and y
    for (const unsigned int n : {16u, 32u})
      {
        const bool y_periodic = walls == 1, x_periodic = walls != 2;
        const auto amg =
          project_gradient("finite element", n, false, y_periodic, x_periodic);
        const auto fft =
          project_gradient("finite element", n, true, y_periodic, x_periodic);
        double max = 0;
        for (std::size_t p = 0; p < amg.pressure.size(); ++p)
          max = std::max(max, std::abs(amg.pressure[p] - fft.pressure[p]));
        if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
          std::cout << "x periodic " << x_periodic << ", y periodic "
                    << y_periodic << ", n = " << n << ": CG steps AMG "
                    << amg.iterations << ", FFT " << fft.iterations
                    << "; max |phi_AMG - phi_FFT| / (rho/dt) "
                    << max / (rho / dt) << std::endl;
        EXPECT_LT(max / (rho / dt), 1e-9);
        EXPECT_LE(fft.iterations, 6u);
        if (n == 32)
          {
            EXPECT_GT(amg.iterations, 2 * fft.iterations);
          }
      }
}

TEST(PressureProjection, FiniteDifferenceAndFiniteElementAgree)
{
  // Both approximate the same phi to O(h^2), so their difference must
  // shrink at second order too.
  std::vector<double> differences;
  for (const unsigned int n : {16u, 32u})
    {
      const auto fd  = project_gradient("finite difference", n);
      const auto fe  = project_gradient("finite element", n);
      double     max = 0, mean = 0;
      for (std::size_t p = 0; p < fd.pressure.size(); ++p)
        mean += (fd.pressure[p] - fe.pressure[p]) / fd.pressure.size();
      for (std::size_t p = 0; p < fd.pressure.size(); ++p)
        max = std::max(max, std::abs(fd.pressure[p] - fe.pressure[p] - mean));
      differences.push_back(max / (rho / dt));
    }
  EXPECT_GT(std::log2(differences[0] / differences[1]), 1.8);
}

TEST(PressureProjection, FiniteDifferenceCgMatchesDirectSolve)
{
  const CartesianGrid                   grid(MPI_COMM_WORLD,
                           {{Lx, Ly, Lz}},
                           {{16, 8, 8}},
                           {{true, false, true}});
  FiniteDifferencePressure              pressure(grid);
  dealii::TrilinosWrappers::MPI::Vector f(grid.locally_owned_dofs(),
                                          MPI_COMM_WORLD),
    p_cg(f), p_direct(f), rhs(f);
  for (const auto dof : grid.locally_owned_dofs())
    {
      const auto ijk = grid.lattice_index(dof);
      f[dof]         = std::sin(0.3 + ijk[0]) * std::cos(0.7 * ijk[1] + ijk[2]);
    }
  f.compress(dealii::VectorOperation::insert);
  pressure.solve(f, p_cg, 1e-12);

  // The same pinned system by a direct solve.
  pressure.right_hand_side(f, rhs);
  dealii::SolverControl                  control(1, 0);
  dealii::TrilinosWrappers::SolverDirect direct(control);
  direct.solve(pressure.matrix(), p_direct, rhs);
  pressure.normalize(p_direct);
  p_direct -= p_cg;
  EXPECT_LT(p_direct.linfty_norm(), 1e-8 * p_cg.linfty_norm());
}

TEST(PressureProjection, FftEqualsConvergedCg)
{
  // The FFT solve is the exact reference of the FD operator: CG + AMG at a
  // tight tolerance must reproduce it, walls in y, periodic y, and walls
  // in x and y (cosine modes in x) alike.
  for (const std::array<bool, 3> periodic :
       {std::array<bool, 3>{{true, false, true}},
        std::array<bool, 3>{{true, true, true}},
        std::array<bool, 3>{{false, false, true}}})
    {
      const std::array<unsigned int, 3> cells = {{16, 12, 8}};
      const CartesianGrid grid(MPI_COMM_WORLD, {{Lx, Ly, Lz}}, cells, periodic);
      const LatticeLayout layout(cells, periodic, {{Lx / 16, Ly / 12, Lz / 8}});
      LatticeTransfer     transfer(grid, layout);
      std::vector<double> f(layout.size()), p_fft(layout.size()),
        p_cg(layout.size());
      for (std::size_t q = 0; q < f.size(); ++q)
        f[q] = std::sin(0.37 * q) + 0.2 * std::cos(1.3 * q);
      FftPressure(layout).solve(f.data(), p_fft.data());

      FiniteDifferencePressure              cg(grid);
      dealii::TrilinosWrappers::MPI::Vector f_dofs(grid.locally_owned_dofs(),
                                                   MPI_COMM_WORLD),
        p_dofs(f_dofs);
      transfer.to_dofs(f.data(), f_dofs);
      cg.solve(f_dofs, p_dofs, 1e-13);
      transfer.to_lattice(p_dofs, p_cg.data());
      double max = 0, size = 0;
      for (std::size_t q = 0; q < f.size(); ++q)
        {
          max  = std::max(max, std::abs(p_fft[q] - p_cg[q]));
          size = std::max(size, std::abs(p_fft[q]));
        }
      EXPECT_LT(max, 1e-9 * size)
        << "periodic " << periodic[0] << periodic[1] << periodic[2];
      EXPECT_GT(size, 1e-3);
    }
}
