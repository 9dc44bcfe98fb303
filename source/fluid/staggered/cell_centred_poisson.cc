#include <capsule/fluid/staggered/cell_centred_cg_poisson.h>
#include <capsule/fluid/staggered/cell_centred_fft_poisson.h>
#include <capsule/fluid/staggered/cell_centred_poisson.h>

namespace Capsule
{
  std::unique_ptr<CellCentredPoisson>
  CellCentredPoisson::create(const PressureSolver solver,
                             const LatticeLayout &cells,
                             const MPI_Comm       communicator,
                             const double         tolerance)
  {
    if (solver == PressureSolver::finite_difference)
      return std::make_unique<CellCentredCgPoisson>(cells,
                                                    communicator,
                                                    tolerance);
    return std::make_unique<CellCentredFftPoisson>(cells);
  }
} // namespace Capsule
