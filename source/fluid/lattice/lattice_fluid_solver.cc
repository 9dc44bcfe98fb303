#include <capsule/fluid/lattice/lattice_fluid_solver.h>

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
} // namespace Capsule
