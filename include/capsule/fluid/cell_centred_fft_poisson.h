#ifndef capsule_fluid_cell_centred_fft_poisson_h
#define capsule_fluid_cell_centred_fft_poisson_h

#include <capsule/fluid/cell_centred_poisson.h>
#include <capsule/fluid/lattice_layout.h>

#include <vector>

namespace Capsule
{
  /**
   * The direct solve of the staggered grid's pressure Poisson equation
   * (CellCentredPoisson). The operator is diagonal in the real
   * Fourier basis of a periodic direction and in the cosine basis
   * cos(pi k (i + 1/2) / n) of a wall direction, so one three-dimensional
   * real-to-real FFTW transform (R2HC or REDFT10 per direction), a division
   * by the eigenvalues and the inverse transform solve it exactly, in
   * O(N log N) and without iterations. The constant mode, the null space,
   * is set to zero.
   */
  class CellCentredFftPoisson : public CellCentredPoisson
  {
  public:
    /** @p cells: one point per cell, n per direction. */
    explicit CellCentredFftPoisson(const LatticeLayout &cells);

    ~CellCentredFftPoisson() override;

    CellCentredFftPoisson(const CellCentredFftPoisson &) = delete;
    CellCentredFftPoisson &
    operator=(const CellCentredFftPoisson &) = delete;

    /** Direct: 0 iterations. */
    SolveReport
    solve(std::vector<double> &field) override;

  private:
    /** 1 / (sum of the 1D eigenvalues) per transformed entry, divided by
     * the transforms' scaling; 0 for the constant mode. */
    std::vector<double> inverse_eigenvalue;
    std::vector<double> buffer;
    void               *forward  = nullptr;
    void               *backward = nullptr;
  };
} // namespace Capsule

#endif
