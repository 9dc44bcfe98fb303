#ifndef capsule_fluid_fft_pressure_h
#define capsule_fluid_fft_pressure_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/tridiagonal_solver.h>

#include <complex>
#include <vector>

namespace Capsule
{
  /**
   * A direct solve of the finite-difference pressure operator (the same
   * dual-cell 7-point -Laplacian as FiniteDifferencePressure) on a lattice
   * periodic in x and z: real FFTs (FFTW) in x and z diagonalize it, which
   * leaves one tridiagonal system along y per Fourier mode (Neumann walls,
   * or cyclic when y is periodic too). It is exact to round-off, costs
   * O(N log N), and works on the lattice arrays every rank holds, so under
   * MPI each rank solves the whole problem itself.
   *
   * The singular mode (k_x = k_z = 0) is solved with one point held at zero;
   * solve() returns the solution with zero volume-weighted mean.
   */
  class FftPressure
  {
  public:
    /** Plans the transforms once, with FFTW_ESTIMATE: FFTW_MEASURE picks
     * plans by timing, so ranks could differ at round-off, and the
     * replicated fields must stay identical on every rank. Throws
     * InputError if x or z is not periodic. */
    explicit FftPressure(const LatticeLayout &layout);

    ~FftPressure();

    FftPressure(const FftPressure &) = delete;
    FftPressure &
    operator=(const FftPressure &) = delete;

    /** Solves -Lap_h p = f for point values @p f (lattice arrays). */
    void
    solve(const double *f, double *p);

  private:
    const LatticeLayout &layout;
    const unsigned int   nx, ny, nz, nkx;
    /** Eigenvalues of the x and z second differences, per wave number. */
    std::vector<double> lambda_x, lambda_z;
    std::vector<double> real_buffer;
    /** Per j-plane, (kz, kx): read as doubles, entry j of the real or
     * imaginary part of mode m sits at j * 2 n_modes + 2 m (+ 1). */
    std::vector<std::complex<double>> spectrum;
    /** The y systems of all modes, real and imaginary parts as separate
     * systems with the same matrix, interleaved as the spectrum: one
     * batched solve with contiguous inner loops. Built once. */
    std::vector<double> lower, diag, upper;
    TridiagonalSolver   solver;
    void               *forward_plan  = nullptr;
    void               *backward_plan = nullptr;
  };
} // namespace Capsule

#endif
