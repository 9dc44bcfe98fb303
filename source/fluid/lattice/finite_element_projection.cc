#include <capsule/fluid/lattice/finite_element_projection.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

namespace Capsule
{
  using namespace dealii;

  FiniteElementProjection::FiniteElementProjection(
    const CartesianGrid &grid,
    const LatticeLayout &layout,
    const double         relative_tolerance,
    const bool           fft_preconditioner)
    : transfer(grid, layout)
    , tolerance(relative_tolerance)
    , fft(
        fft_preconditioner ?
          std::make_unique<FftPressure>(layout,
                                        FftPressure::Operator::finite_element) :
          nullptr)
    , fft_buffer(fft ? layout.size() : 0)
    , operators(grid.dof_handler(),
                grid.constraints(),
                grid.get_communicator(),
                fft ?
                  FiniteElementPressure::Preconditioner(
                    [this, &grid](TrilinosWrappers::MPI::Vector       &dst,
                                  const TrilinosWrappers::MPI::Vector &src) {
                      // Constrained rows (periodic copies) stay zero, so
                      // the preconditioner is symmetric.
                      transfer.to_lattice(src, fft_buffer.data());
                      fft->apply_inverse(fft_buffer.data(), fft_buffer.data());
                      transfer.to_dofs(fft_buffer.data(), dst);
                      grid.constraints().set_zero(dst);
                    }) :
                  FiniteElementPressure::Preconditioner(),
                /*weak_derivatives=*/false)
    , q1(layout)
    , point_values(layout.size())
  {
    weak.reinit(grid.locally_owned_dofs(), grid.get_communicator());
    phi.reinit(weak);
  }



  SolveReport
  FiniteElementProjection::project(const double                        dt,
                                   const double                        density,
                                   const std::vector<unsigned char>   &on_wall,
                                   std::array<std::vector<double>, 3> &u,
                                   std::vector<double>                &pressure)
  {
    // rhs = -(rho/dt) sum_d B_d u*_d; solve() makes it mean-free.
    q1.weak_divergence(u, point_values.data());
    for (auto &v : point_values)
      v *= -density / dt;
    transfer.to_dofs(point_values.data(), weak);
    // Warm start from the caller's last solution, so that the whole state
    // lives in the lattice arrays (and a checkpoint).
    transfer.to_dofs(pressure.data(), phi);
    const SolveReport report = operators.solve(weak, phi, tolerance);
    transfer.to_lattice(phi, pressure.data());
    subtract_gradient(pressure, dt / density, nullptr, on_wall, u);
    return report;
  }



  void
  FiniteElementProjection::subtract_gradient(
    const std::vector<double>          &pressure,
    const double                        factor,
    const double                       *weight,
    const std::vector<unsigned char>   &on_wall,
    std::array<std::vector<double>, 3> &u)
  {
    const std::vector<double> &inverse_mass = q1.inverse_lumped_mass();
    for (unsigned int d = 0; d < 3; ++d)
      {
        q1.weak_derivative(d, pressure.data(), point_values.data());
        for (std::size_t q = 0; q < point_values.size(); ++q)
          if (!on_wall[q])
            u[d][q] -= (weight ? factor * weight[q] : factor) *
                       inverse_mass[q] * point_values[q];
      }
  }



  double
  FiniteElementProjection::max_divergence(
    const std::array<std::vector<double>, 3> &u,
    const std::vector<unsigned char>         &on_wall)
  {
    q1.weak_divergence(u, point_values.data());
    const std::vector<double> &inverse_mass = q1.inverse_lumped_mass();
    for (std::size_t q = 0; q < point_values.size(); ++q)
      point_values[q] *= inverse_mass[q];
    return max_off_wall(point_values, on_wall);
  }
} // namespace Capsule
