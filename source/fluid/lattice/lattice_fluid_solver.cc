#include <capsule/fluid/lattice/lattice_fluid_solver.h>
#include <capsule/fluid/lattice/velocity_coupling.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace Capsule
{
  const LatticeLayout *
  LatticeFluidSolver::cell_layout() const
  {
    return nullptr;
  }



  const LatticeLayout &
  LatticeFluidSolver::velocity_layout(unsigned int) const
  {
    return layout();
  }



  std::array<double, 3>
  LatticeFluidSolver::velocity_origin(unsigned int) const
  {
    return grid().lower_corner();
  }



  std::string
  LatticeFluidSolver::mesh_summary() const
  {
    const CartesianGrid &g = grid();
    return std::to_string(g.n_cells(0)) + " x " + std::to_string(g.n_cells(1)) +
           " x " + std::to_string(g.n_cells(2)) + " cells";
  }



  MPI_Comm
  LatticeFluidSolver::get_communicator() const
  {
    return grid().get_communicator();
  }
  std::unique_ptr<NodeCoupling>
  LatticeFluidSolver::make_coupling(const Kernel &kernel)
  {
    return std::make_unique<VelocityCoupling>(*this, kernel);
  }



  FluidSolver::FlowStatistics
  LatticeFluidSolver::flow_statistics(const FluidParameters &p) const
  {
    const LatticeLayout &l       = layout();
    const double         density = p.density();
    const double         cell_volume =
      p.extent[0] * p.extent[1] * p.extent[2] /
      (double(p.n_cells[0]) * p.n_cells[1] * p.n_cells[2]);
    const auto &u      = output_fields().velocity;
    double      energy = 0, speed = 0;
    for (std::size_t q = 0; q < l.size(); ++q)
      {
        const double u2 =
          u[0][q] * u[0][q] + u[1][q] * u[1][q] + u[2][q] * u[2][q];
        energy += 0.5 * density * u2 * cell_volume;
        speed = std::max(speed, u2);
      }
    return {energy, std::sqrt(speed)};
  }



  std::vector<std::array<double, 4>>
  LatticeFluidSolver::centre_line_profile() const
  {
    const LatticeLayout &l     = layout();
    const auto          &lower = grid().lower_corner();
    const auto          &u     = output_fields().velocity;
    const unsigned int   i = l.n_points(0) / 2, k = l.n_points(2) / 2;
    std::vector<std::array<double, 4>> rows;
    for (unsigned int j = 0; j < l.n_points(1); ++j)
      {
        const auto q = l.index(i, j, k);
        rows.push_back(
          {{lower[1] + j * l.spacing(1), u[0][q], u[1][q], u[2][q]}});
      }
    return rows;
  }
} // namespace Capsule
