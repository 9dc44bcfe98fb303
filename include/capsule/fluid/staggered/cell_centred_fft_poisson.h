#ifndef capsule_fluid_staggered_cell_centred_fft_poisson_h
#define capsule_fluid_staggered_cell_centred_fft_poisson_h

#include <capsule/fluid/staggered/cell_centred_poisson.h>
#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/spectral_lines.h>

#include <memory>
#include <vector>

namespace Capsule
{
  /**
   * The direct solve of the staggered grid's pressure Poisson equation
   * (CellCentredPoisson). The operator is diagonal in the Fourier basis of
   * a periodic direction and in the cosine basis cos(pi k (i + 1/2) / n) of
   * a wall direction. With z periodic and walls in y (simple shear,
   * planar extension) it transforms x and z only and solves one
   * tridiagonal system along y per mode (SpectralLines, the vertex
   * lattice's FftPressure too): six times faster than a three-dimensional
   * real-to-real transform, which the other boxes use (R2HC or REDFT10 per
   * direction, a division by the eigenvalues, the inverse). Exact to
   * round-off, no iterations; the constant mode, the null space, is set to
   * zero.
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
    /** Plans and eigenvalues of the three-dimensional transform. */
    void
    plan_cube(const LatticeLayout &cells);

    /** Cells along y. */
    const unsigned int n_y;
    /** The transforms in x and z with tridiagonal lines in y, or null
     * (the cube). */
    std::unique_ptr<SpectralLines> lines;
    /** The cube: its field, 1 / (sum of the 1D eigenvalues) per
     * transformed entry, divided by the transforms' scaling (0 for the
     * constant mode), and its plans. */
    std::vector<double> buffer;
    std::vector<double> inverse_eigenvalue;
    void               *forward = nullptr, *backward = nullptr;
  };
} // namespace Capsule

#endif
