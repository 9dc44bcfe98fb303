#ifndef capsule_fluid_fft_pressure_h
#define capsule_fluid_fft_pressure_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/tridiagonal_solver.h>

#include <complex>
#include <vector>

namespace Capsule
{
  /**
   * A direct solve of a pressure operator on a lattice periodic in z:
   * real FFTs (FFTW) in z and in x, or cosine transforms (DCT-I, the
   * eigenvectors of the node-centred Neumann operators) in x between
   * walls, diagonalize it, which leaves one tridiagonal system along y per
   * mode (Neumann walls, or cyclic when y is periodic too). Two operators
   * have this structure:
   * - finite difference: the dual-cell 7-point -Laplacian of
   *   FiniteDifferencePressure, acting on point values;
   * - finite element: the Q1 stiffness matrix on the uniform mesh,
   *   K = K_x M_y M_z + M_x K_y M_z + M_x M_y K_z (1D stiffness and
   *   consistent mass; exact for trilinear elements on boxes), acting on
   *   integrated (weak) right-hand sides.
   * Exact to round-off, O(N log N), on the lattice arrays every rank holds,
   * so under MPI each rank solves the whole problem itself.
   *
   * The singular mode (k_x = k_z = 0) has its y-row j = 0 decoupled:
   * solve() holds it at zero, apply_inverse() keeps its diagonal, so that
   * the inverse is definite.
   */
  class FftPressure
  {
  public:
    /** Plans the transforms once, with FFTW_ESTIMATE: FFTW_MEASURE picks
     * plans by timing, so ranks could differ at round-off, and the
     * replicated fields must stay identical on every rank. Throws
     * InputError if z is not periodic. */
    enum class Operator
    {
      finite_difference,
      finite_element
    };

    explicit FftPressure(const LatticeLayout &layout,
                         Operator             op = Operator::finite_difference);

    ~FftPressure();

    FftPressure(const FftPressure &) = delete;
    FftPressure &
    operator=(const FftPressure &) = delete;

    /** Solves -Lap_h p = f for point values @p f (lattice arrays; the
     * finite-difference operator): f is made consistent with the constant
     * null space, p has zero volume-weighted mean. */
    void
    solve(const double *f, double *p);

    /** p = A^-1 f for the operator with the singular mode's row j = 0
     * decoupled: symmetric positive definite, a preconditioner for CG on
     * the pinned operator. @p f and @p p may alias. */
    void
    apply_inverse(const double *f, double *p);

  private:
    /** The transform, the y solves and the inverse transform of
     * #real_buffer, in place; @p consistent: remove the singular mode's
     * volume-weighted mean first (point values). */
    void
    transform_and_solve(bool consistent);

    const LatticeLayout &layout;
    const Operator       op;
    /** x between walls: cosine modes (DCT-I) instead of Fourier modes. */
    const bool x_walls;
    /** Lattice points; modes stored in x and z. */
    const unsigned int  nx, ny, nz, nkx, nkz;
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
    void               *cosine_plan   = nullptr;
  };
} // namespace Capsule

#endif
