#ifndef capsule_fluid_staggered_cell_centred_cg_poisson_h
#define capsule_fluid_staggered_cell_centred_cg_poisson_h

#include <capsule/fluid/staggered/cell_centred_poisson.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/pinned_laplacian.h>

#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace Capsule
{
  /**
   * The staggered grid's cell Poisson equation (CellCentredPoisson) by
   * Trilinos CG preconditioned with ML AMG, the paper's choice of an
   * iterative solver: the comparison for the direct FFT solve. The rows are
   * the cells, distributed in k-slabs, a PinnedLaplacian with cell 0
   * pinned; the constant is removed afterwards. The solution is gathered
   * onto every rank. The previous phi is the start of the next solve.
   */
  class CellCentredCgPoisson : public CellCentredPoisson
  {
  public:
    CellCentredCgPoisson(const LatticeLayout &cells,
                         MPI_Comm             communicator,
                         double               tolerance);

    SolveReport
    solve(std::vector<double> &field) override;

  private:
    const MPI_Comm communicator;
    const double   tolerance;
    /** Rows per rank and their offsets, for the gather. */
    std::vector<int>                      counts, offsets;
    dealii::IndexSet                      owned;
    PinnedLaplacian                       laplacian;
    dealii::TrilinosWrappers::MPI::Vector rhs, solution;
    std::vector<double>                   local;
  };
} // namespace Capsule

#endif
