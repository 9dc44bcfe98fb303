#ifndef capsule_fluid_staggered_cell_centred_fft_poisson_h
#define capsule_fluid_staggered_cell_centred_fft_poisson_h

#include <capsule/fluid/staggered/cell_centred_poisson.h>
#include <capsule/fluid/lattice_layout.h>

#include <complex>
#include <vector>

namespace Capsule
{
  /**
   * The direct solve of the staggered grid's pressure Poisson equation
   * (CellCentredPoisson). The operator is diagonal in the Fourier basis of
   * a periodic direction and in the cosine basis cos(pi k (i + 1/2) / n) of
   * a wall direction. With z periodic and walls in y (simple shear,
   * planar extension) it transforms x and z only (a cosine transform
   * between x walls, then a real-to-complex FFT) and solves one
   * tridiagonal system along y per mode, with the factors computed once:
   * six times faster than a three-dimensional real-to-real transform,
   * which the other boxes use (R2HC or REDFT10 per direction, a division
   * by the eigenvalues, the inverse). Exact to round-off, no iterations;
   * the constant mode, the null space, is set to zero.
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

    /** Plans and line factors of the transforms in x and z with
     * tridiagonal lines in y. */
    void
    plan_lines(const LatticeLayout &cells);

    /** The y lines of the spectrum, solved in place. */
    void
    solve_lines();

    const bool         lines_in_y;
    const unsigned int n_y;
    /** Points of the spectrum in x and z (half of one of them, r2c). */
    unsigned int        m_x = 0, m_z = 0;
    std::vector<double> buffer;
    /** The cube: 1 / (sum of the 1D eigenvalues) per transformed entry,
     * divided by the transforms' scaling; 0 for the constant mode. */
    std::vector<double> inverse_eigenvalue;
    /** The lines, entry i + m_x (j + n_y k): the Thomas sweep
     * s_j = f_j rhs_factor_j + s_(j-1) carry_factor_j,
     * x_j = s_j - upper_factor_j x_(j+1), scaling included. */
    std::vector<double>               rhs_factor, carry_factor, upper_factor;
    std::vector<std::complex<double>> spectrum;
    void                             *forward = nullptr, *backward = nullptr;
    void *cosine_forward = nullptr, *cosine_backward = nullptr;
  };
} // namespace Capsule

#endif
