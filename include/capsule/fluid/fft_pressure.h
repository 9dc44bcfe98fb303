#ifndef capsule_fluid_fft_pressure_h
#define capsule_fluid_fft_pressure_h

#include <capsule/fluid/lattice_layout.h>
#include <capsule/fluid/spectral_lines.h>

namespace Capsule
{
  /**
   * A direct solve of a pressure operator on the vertex lattice, periodic
   * in z, by SpectralLines (Fourier modes in z and x, or cosine modes in x
   * between walls; one tridiagonal system along y per mode, Neumann walls
   * or cyclic). Two operators have this structure:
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
    enum class Operator
    {
      finite_difference,
      finite_element
    };

    /** Plans the transforms and factorizes the y systems once. Throws
     * InputError if z is not periodic. */
    explicit FftPressure(const LatticeLayout &layout,
                         Operator             op = Operator::finite_difference);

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
    /** The transform, the y solves and the inverse transform of the
     * lines' field, in place; @p consistent: remove the singular mode's
     * volume-weighted mean first (point values). */
    void
    transform_and_solve(bool consistent);

    const LatticeLayout &layout;
    const Operator       op;
    SpectralLines        lines;
  };
} // namespace Capsule

#endif
