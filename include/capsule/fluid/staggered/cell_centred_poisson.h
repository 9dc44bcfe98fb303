#ifndef capsule_fluid_staggered_cell_centred_poisson_h
#define capsule_fluid_staggered_cell_centred_poisson_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/pressure_projection.h>

#include <deal.II/base/mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace Capsule
{
  /**
   * The staggered grid's pressure Poisson equation -Lap_h phi = f on the
   * cells, with the cell-centred 7-point Laplacian: periodic directions
   * wrap, walls are Neumann (the mirror phi_{-1} = phi_0, which is what the
   * divergence of face gradients with fixed wall normal velocities gives).
   * Fields are whole cell arrays (LatticeLayout order) on every rank; phi
   * is returned mean-free.
   */
  class CellCentredPoisson
  {
  public:
    virtual ~CellCentredPoisson() = default;

    /** 'finite difference FFT': the direct CellCentredFftPoisson;
     * 'finite difference': CellCentredCgPoisson (CG + ML AMG, relative
     * tolerance @p tolerance). */
    static std::unique_ptr<CellCentredPoisson>
    create(PressureSolver       solver,
           const LatticeLayout &cells,
           MPI_Comm             communicator,
           double               tolerance);

    /** Overwrites @p field (f on entry, its mean ignored) with phi. */
    virtual SolveReport
    solve(std::vector<double> &field) = 0;
  };
} // namespace Capsule

#endif
